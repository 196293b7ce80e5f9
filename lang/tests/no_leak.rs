//! Checking and formatting free everything they allocate: the parser was built with chumsky's
//! `Recursive::declare`, whose clones inside its own definition form a cycle of `Rc`s, and every
//! parse leaked the whole parser (11 KB; the language server parses on every keystroke). Found
//! by the fuzz target `asm` under LeakSanitizer; here a counting allocator shows what stays.

use asmrep::check::{analyze, StdlibOnly};
use asmrep::syntax::format;
use asmrep::SourceFile;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};

struct Counting;

static LIVE: AtomicIsize = AtomicIsize::new(0);

// SAFETY: every call is passed on to the system allocator unchanged; only the count is added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE.fetch_add(layout.size() as isize, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size() as isize, Ordering::SeqCst);
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

#[test]
fn checking_and_formatting_leave_nothing_allocated() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/c_running_opening_center.asm"
    );
    let text = std::fs::read_to_string(path).unwrap();
    // A file with a syntax error too, which is parsed a second time for the messages.
    let broken = text.replace("layout {", "layout {{");
    let run = || {
        for text in [&text, &broken] {
            analyze(&SourceFile::new("rules.asm", text.as_str()), &StdlibOnly);
            let _ = format(text);
        }
    };
    run(); // whatever is built once and kept (the stdlib's tables) is built now
    let before = LIVE.load(Ordering::SeqCst);
    for _ in 0..100 {
        run();
    }
    let kept = LIVE.load(Ordering::SeqCst) - before;
    assert!(kept < 4096, "100 checks kept {kept} bytes allocated");
}
