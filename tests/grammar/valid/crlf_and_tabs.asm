# Written on Windows, with tabs: CRLF line ends and tab indents are blanks to the lexer.
asmrep 1

use std::formats::NF

block {
	unit	= NF
}

pattern {
	bond	= stack
}

layout {
	align	= wall_center
	anchor	= unit_center
}
