//! How `asmc` writes a task spec: a large wall's pieces ([`Pieces`]) on every core, sent to the
//! output in order, so the bytes are those of writing them one after another, in the memory of
//! a few pieces. The calling thread writes pieces too, so a helper that is slow to start does
//! not hold the output up for long; but on a loaded machine, joining it can still cost a
//! millisecond (the README's Performance section measures this; `RAYON_NUM_THREADS=1`
//! avoids it).
//!
//! The core's compile benchmark includes this file, to measure what `asmc` does.

use asmrep::pipeline::Spec;
use asmrep::spec::Pieces;
use std::io::{self, Write};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Condvar, Mutex, MutexGuard, PoisonError};

/// The fewest pieces worth more threads than the caller's: a wall of some 2,000 units, whose
/// records take longer to write than a thread takes to start.
const PARALLEL_FROM: usize = 12;

/// Pieces written ahead of the output, per thread: enough that no thread waits while a piece
/// goes out, few enough to be little memory.
const AHEAD_PER_THREAD: usize = 2;

/// Writes `spec` to `w`; its pieces on every core when the wall is large and no other wall is
/// being written beside it (`--all` and `build` keep the cores busy with walls already). As many
/// threads as rayon's pool has, so that `RAYON_NUM_THREADS` bounds every thread `asmc` uses.
pub fn write_spec(spec: &Spec, w: &mut dyn Write) -> io::Result<()> {
    let pieces = spec.pieces();
    let helpers = rayon::current_num_threads() - 1;
    if rayon::current_thread_index().is_some() || pieces.count() < PARALLEL_FROM || helpers == 0 {
        // One thread: the core's own writer, without the hand-over between threads.
        return spec.write(w);
    }
    write_pieces(&pieces, w, helpers)
}

struct State {
    /// The next piece to write.
    next: usize,
    /// How many pieces have gone to the output.
    sent: usize,
    /// The pieces written and not sent yet (piece `k` at `k % window`).
    done: Vec<Option<(Vec<u8>, io::Result<()>)>>,
    /// The buffers of pieces sent, for the next pieces.
    spare: Vec<Vec<u8>>,
    /// The output failed: no more pieces are written.
    stopped: bool,
}

/// Writes `pieces` to `w` in order, on this thread and `helpers` more.
fn write_pieces(pieces: &Pieces, w: &mut dyn Write, helpers: usize) -> io::Result<()> {
    let window = (helpers + 1) * AHEAD_PER_THREAD;
    let state = Mutex::new(State {
        next: 0,
        sent: 0,
        done: (0..window).map(|_| None).collect(),
        spare: Vec::new(),
        stopped: false,
    });
    let changed = Condvar::new();
    let lock = || state.lock().unwrap_or_else(PoisonError::into_inner);
    let wait = |guard| changed.wait(guard).unwrap_or_else(PoisonError::into_inner);
    // The next piece, when it may be written ahead of the output now.
    let take = |state: &mut MutexGuard<State>| {
        (!state.stopped && state.next < pieces.count() && state.next < state.sent + window).then(|| {
            state.next += 1;
            (state.next - 1, state.spare.pop().unwrap_or_default())
        })
    };
    let write_one = |(piece, mut bytes): (usize, Vec<u8>)| {
        bytes.clear();
        // A bug in the core must not leave the output waiting for this piece.
        let written =
            catch_unwind(AssertUnwindSafe(|| pieces.write(piece, &mut bytes))).unwrap_or_else(|_| {
                Err(io::Error::other(
                    "the spec writer failed (a bug: please report it)",
                ))
            });
        lock().done[piece % window] = Some((bytes, written));
        changed.notify_all();
    };
    std::thread::scope(|s| {
        for _ in 0..helpers {
            s.spawn(|| loop {
                let mut guard = lock();
                let job = loop {
                    if guard.stopped || guard.next == pieces.count() {
                        return;
                    }
                    if let Some(job) = take(&mut guard) {
                        break job;
                    }
                    guard = wait(guard);
                };
                drop(guard);
                write_one(job);
            });
        }
        let mut guard = lock();
        while guard.sent < pieces.count() {
            let slot = guard.sent % window;
            if let Some((bytes, written)) = guard.done[slot].take() {
                drop(guard);
                let sent = written.and_then(|()| w.write_all(&bytes));
                guard = lock();
                guard.spare.push(bytes);
                if sent.is_err() {
                    guard.stopped = true;
                }
                changed.notify_all();
                sent?;
                guard.sent += 1;
            } else if let Some(job) = take(&mut guard) {
                drop(guard);
                write_one(job);
                guard = lock();
            } else {
                guard = wait(guard);
            }
        }
        drop(guard);
        w.flush()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fails its `fail_at`th write.
    struct FailingAt {
        writes: usize,
        fail_at: usize,
        bytes: Vec<u8>,
    }

    impl Write for FailingAt {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            self.writes += 1;
            if self.writes == self.fail_at {
                return Err(io::Error::other("disk full"));
            }
            self.bytes.extend_from_slice(buf);
            Ok(buf.len())
        }

        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    /// The 100 m wall with 24 openings: some 50 pieces, many windows' worth.
    fn long_wall(run: impl FnOnce(&Spec)) {
        let case = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../tests/compile/sequence_reach_windows_100_m_wall_with_openings");
        let rules = asmrep::SourceFile::new(
            "rules.asm",
            std::fs::read_to_string(case.join("rules.asm")).unwrap(),
        );
        let analysis = asmrep::check::analyze(&rules, &asmrep::check::StdlibOnly);
        let model = std::fs::read(case.join("elem.json")).unwrap();
        let walls = asmrep::elem::from_json(&String::from_utf8_lossy(&model))
            .unwrap()
            .walls;
        let asmrep = analysis.asmrep.expect("the rules check");
        let inputs = asmrep::pipeline::Inputs::new(&asmrep, &analysis.spans, &rules, "elem.json", &model);
        let wall = inputs.compile(&walls[0]);
        let spec = wall.spec().expect("the wall is laid");
        assert!(
            spec.pieces().count() > 3 * PARALLEL_FROM / 2,
            "{} pieces",
            spec.pieces().count()
        );
        run(&spec);
    }

    #[test]
    fn pieces_on_several_threads_are_sent_in_order() {
        long_wall(|spec| {
            for helpers in [0, 1, 3] {
                let mut out = Vec::new();
                write_pieces(&spec.pieces(), &mut out, helpers).unwrap();
                assert!(
                    out == spec.to_vec(),
                    "{helpers} helpers: not the bytes of Spec::write"
                );
            }
        });
    }

    #[test]
    fn a_failing_output_stops_the_helpers_and_is_the_error() {
        long_wall(|spec| {
            for fail_at in [1, 3, 20] {
                let mut out = FailingAt {
                    writes: 0,
                    fail_at,
                    bytes: Vec::new(),
                };
                let error = write_pieces(&spec.pieces(), &mut out, 2).unwrap_err();
                assert_eq!(error.to_string(), "disk full");
                assert!(
                    spec.to_vec().starts_with(&out.bytes),
                    "what was sent is the spec's start"
                );
            }
        });
    }
}
