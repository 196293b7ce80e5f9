asmrep 1

use "input.asm"

pattern half {
    bond = running
}
