//! Writing outputs so that nothing is lost and nothing is destroyed.
//!
//! A file is written to a temporary beside it, flushed to disk and renamed over the target, so
//! that a reader never sees half of one. The target must be new or a regular file: never a
//! device, FIFO, socket or directory, nor a symbolic link (renaming would replace the link;
//! writing through it could reach anything), and never a file this run has read
//! ([`note_input`]: `asmc elem m.ifc -o m.ifc` would destroy the model). Temporaries are
//! removed on SIGINT and SIGTERM ([`remove_temporaries_on_signals`]); one left behind by a
//! killed run has the same name as ours and no process holding its lock, so the next write
//! to the same target takes it over.

use std::fs::{File, OpenOptions};
use std::io::{Error, ErrorKind, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The files this run has read, by device and inode (so that another name of the same file is
/// recognised too).
static INPUTS: Mutex<Vec<(u64, u64)>> = Mutex::new(Vec::new());

/// Temporaries being written, for the signal handler to remove.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Records that `file` is an input of this run: no output may replace it.
pub fn note_input(file: &File) {
    if let Some(id) = file.metadata().ok().and_then(|m| file_id(&m)) {
        INPUTS.lock().unwrap_or_else(|e| e.into_inner()).push(id);
    }
}

#[cfg(unix)]
fn file_id(metadata: &std::fs::Metadata) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    Some((metadata.dev(), metadata.ino()))
}

#[cfg(not(unix))]
fn file_id(_: &std::fs::Metadata) -> Option<(u64, u64)> {
    None
}

pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    write_atomic_with(path, |file| file.write_all(bytes))
}

/// Like [`write_atomic`], for output produced piece by piece: `fill` writes into a buffered
/// temporary file, so large outputs need not be held in memory. If `fill` fails, the target is
/// left as it was.
pub fn write_atomic_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    check_target(path, &inputs(), Replace::NotAnInput)?;
    replace(path, fill)
}

/// Like [`write_atomic_with`], but not flushed to disk: for one of many files written
/// together, which [`sync_file_system`] then makes durable at once (a building's 20,000 wall
/// specs flushed one by one spend more time waiting on the disk than laying the walls). A
/// reader still never sees half a file: it is renamed into place whole.
pub fn write_atomic_unsynced(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    check_target(path, &inputs(), Replace::NotAnInput)?;
    replace_with(path, fill, Sync::Later)
}

/// Flushes to disk everything written to the file system holding `dir`: the files written by
/// [`write_atomic_unsynced`], in one call.
pub fn sync_file_system(dir: &Path) -> std::io::Result<()> {
    let handle = File::open(dir)?;
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::io::AsRawFd;
        // SAFETY: syncfs reads only the open descriptor it is given.
        if unsafe { libc::syncfs(handle.as_raw_fd()) } != 0 {
            return Err(Error::last_os_error());
        }
    }
    #[cfg(not(target_os = "linux"))]
    handle.sync_all()?;
    Ok(())
}

/// Whether a replaced file is flushed before it is renamed into place.
#[derive(PartialEq)]
enum Sync {
    Now,
    Later,
}

/// Rewrites an input in place (`asmc fmt FILE`): the one write that may replace a file this
/// run read. A symbolic link is written through to the file it names, and stays a link.
pub fn rewrite_in_place(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let target = std::fs::canonicalize(path)?;
    check_target(&target, &[], Replace::MayBeAnInput)?;
    replace(&target, |file| file.write_all(bytes))
}

#[derive(PartialEq)]
enum Replace {
    NotAnInput,
    MayBeAnInput,
}

fn inputs() -> Vec<(u64, u64)> {
    INPUTS.lock().unwrap_or_else(|e| e.into_inner()).clone()
}

/// A new path, or a regular file that is not one of `inputs` (unless `replace` allows it).
fn check_target(path: &Path, inputs: &[(u64, u64)], replace: Replace) -> std::io::Result<()> {
    let refuse = |what: &str| {
        Err(Error::new(
            ErrorKind::InvalidInput,
            format!(
                "{} is {what}; outputs are written only to new paths or over regular files",
                path.display()
            ),
        ))
    };
    let metadata = match std::fs::symlink_metadata(path) {
        Ok(metadata) => metadata,
        Err(e) if e.kind() == ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(e),
    };
    let kind = metadata.file_type();
    if kind.is_symlink() {
        return refuse("a symbolic link (give the path of the file it names)");
    }
    if kind.is_dir() {
        return refuse("a directory");
    }
    if !kind.is_file() {
        return refuse("a device, FIFO or socket");
    }
    let is_input = file_id(&metadata).is_some_and(|id| inputs.contains(&id));
    if is_input && replace == Replace::NotAnInput {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            format!(
                "{} is one of this command's inputs; writing it would destroy what is being read (choose another output)",
                path.display()
            ),
        ));
    }
    Ok(())
}

fn replace(path: &Path, fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> std::io::Result<()> {
    replace_with(path, fill, Sync::Now)
}

fn replace_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    sync: Sync,
) -> std::io::Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = path.file_name().ok_or_else(|| {
        Error::new(
            ErrorKind::InvalidInput,
            format!("{} is not a file path", path.display()),
        )
    })?;
    let tmp = dir.join(format!(".{}.asmc-tmp", name.to_string_lossy()));
    let file = open_temporary(&tmp)?;
    PENDING
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(tmp.clone());
    let result = (|| {
        let mut file = std::io::BufWriter::with_capacity(1 << 16, file);
        fill(&mut file)?;
        let file = file.into_inner().map_err(|e| e.into_error())?;
        if sync == Sync::Now {
            file.sync_all()?;
        }
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    PENDING
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .retain(|p| p != &tmp);
    result
}

/// Opens the target's temporary, locked for as long as it is written. One that exists and is
/// not locked was left by a run that was killed: it is taken over (emptied). One that is
/// locked is being written by another run right now.
fn open_temporary(tmp: &Path) -> std::io::Result<File> {
    let mut options = OpenOptions::new();
    options.write(true).create(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        // A link planted under the temporary's name is not followed.
        options.custom_flags(libc::O_NOFOLLOW).mode(0o644);
    }
    let file = options.open(tmp)?;
    if !file.metadata()?.is_file() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            format!("{} is in the way and is not a regular file", tmp.display()),
        ));
    }
    lock_exclusively(&file).map_err(|e| match e.kind() {
        ErrorKind::WouldBlock => Error::new(
            ErrorKind::WouldBlock,
            format!("{} is being written by another process", tmp.display()),
        ),
        _ => e,
    })?;
    file.set_len(0)?;
    Ok(file)
}

#[cfg(unix)]
fn lock_exclusively(file: &File) -> std::io::Result<()> {
    use std::os::fd::AsRawFd;
    // SAFETY: flock on a descriptor we own; the lock goes with the descriptor.
    if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } == 0 {
        Ok(())
    } else {
        Err(Error::last_os_error())
    }
}

#[cfg(not(unix))]
fn lock_exclusively(_: &File) -> std::io::Result<()> {
    Ok(())
}

/// From now on SIGINT and SIGTERM remove the temporaries being written, then end the process
/// as the signal would have. Call first thing in `main`, before any other thread starts: the
/// two signals are blocked in every thread and waited for by one of their own, where removing
/// files is safe (a signal handler could not lock the list).
#[cfg(unix)]
pub fn remove_temporaries_on_signals() {
    // SAFETY: plain libc signal-set manipulation on a set we own; pthread_sigmask affects this
    // thread and is inherited by the threads it starts.
    unsafe {
        let mut set: libc::sigset_t = std::mem::zeroed();
        libc::sigemptyset(&mut set);
        libc::sigaddset(&mut set, libc::SIGINT);
        libc::sigaddset(&mut set, libc::SIGTERM);
        if libc::pthread_sigmask(libc::SIG_BLOCK, &set, std::ptr::null_mut()) != 0 {
            return;
        }
        std::thread::spawn(move || {
            let mut signal = 0;
            if libc::sigwait(&set, &mut signal) != 0 {
                return;
            }
            for tmp in PENDING.lock().unwrap_or_else(|e| e.into_inner()).drain(..) {
                let _ = std::fs::remove_file(tmp);
            }
            // Die of the signal, as without this handler (the exit status says which).
            libc::signal(signal, libc::SIG_DFL);
            libc::pthread_sigmask(libc::SIG_UNBLOCK, &set, std::ptr::null_mut());
            libc::raise(signal);
        });
    }
}

#[cfg(not(unix))]
pub fn remove_temporaries_on_signals() {}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("asmrep-output-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn replaces_the_target_and_leaves_no_temporary() {
        let dir = scratch("replace");
        let target = dir.join("spec.json");
        write_atomic(&target, b"old").unwrap();
        write_atomic(&target, b"new").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failing_writer_leaves_the_old_file_and_no_temporary() {
        let dir = scratch("fail");
        let target = dir.join("spec.json");
        write_atomic(&target, b"old").unwrap();
        let failed = write_atomic_with(&target, |w| {
            w.write_all(b"half")?;
            Err(std::io::Error::other("compiler failed"))
        });
        assert!(failed.is_err());
        assert_eq!(std::fs::read(&target).unwrap(), b"old");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_missing_directory_is_an_error_not_a_panic() {
        assert!(write_atomic(Path::new("/nonexistent-asmrep-dir/x.json"), b"x").is_err());
    }

    #[test]
    fn a_temporary_left_by_a_killed_run_is_taken_over() {
        let dir = scratch("stale");
        let target = dir.join("spec.json");
        std::fs::write(dir.join(".spec.json.asmc-tmp"), vec![b'x'; 4096]).unwrap();
        write_atomic(&target, b"new").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            1,
            "the stale temporary is gone"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn a_temporary_locked_by_another_writer_is_left_alone() {
        let dir = scratch("locked");
        let target = dir.join("spec.json");
        let tmp = dir.join(".spec.json.asmc-tmp");
        let other = open_temporary(&tmp).unwrap();
        let err = write_atomic(&target, b"new").unwrap_err();
        assert!(err.to_string().contains("another process"), "{err}");
        assert!(!target.exists());
        drop(other);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn links_and_special_files_are_not_replaced() {
        let dir = scratch("special");
        let real = dir.join("real.json");
        std::fs::write(&real, b"keep").unwrap();
        let link = dir.join("link.json");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        let err = write_atomic(&link, b"new").unwrap_err();
        assert!(err.to_string().contains("symbolic link"), "{err}");
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read(&real).unwrap(), b"keep");
        for special in ["/dev/null", "/dev/full"] {
            let err = write_atomic(Path::new(special), b"x").unwrap_err();
            assert!(err.to_string().contains("device"), "{special}: {err}");
        }
        assert!(write_atomic(&dir, b"x")
            .unwrap_err()
            .to_string()
            .contains("directory"));
        // Rewriting in place goes through the link and keeps it.
        rewrite_in_place(&link, b"formatted").unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read(&real).unwrap(), b"formatted");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn an_input_is_not_replaced_under_any_of_its_names() {
        // The inputs are given here, not noted: the process-wide list would outlive the file,
        // and its inode could come back as another test's output.
        let dir = scratch("input");
        let model = dir.join("m.ifc");
        std::fs::write(&model, b"model").unwrap();
        let other_name = dir.join("same.ifc");
        std::fs::hard_link(&model, &other_name).unwrap();
        let inputs = [file_id(&std::fs::metadata(&model).unwrap()).unwrap()];
        for path in [&model, &other_name] {
            let err = check_target(path, &inputs, Replace::NotAnInput).unwrap_err();
            assert!(err.to_string().contains("inputs"), "{err}");
            check_target(path, &inputs, Replace::MayBeAnInput).unwrap();
        }
        check_target(&dir.join("elem.json"), &inputs, Replace::NotAnInput).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
