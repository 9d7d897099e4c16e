//! Unpacking an `.fmu` (a zip archive from an untrusted source) without letting it, or another
//! local user, write anywhere but into a fresh private directory, and without letting a small
//! archive exhaust the disk or the memory.
//!
//! * [`UnpackDir`]: `$TMPDIR/hydroarm-fmu-<pid>-<12 random [a-z0-9]>`, created by one `mkdir`
//!   with mode 0700 that fails on an existing path (a new random name is drawn then, up to 16
//!   times), checked to be a directory owned by this user, locked with `flock` for the life of
//!   the process's use of it, removed on drop (also when a panic unwinds). The random suffix
//!   comes from `/dev/urandom`.
//! * [`clean_stale`]: directories of that exact name pattern left by a killed process (SIGKILL,
//!   abort: no drop runs) are removed by the next `Fmu::open_temp` of the same user, but only
//!   when the directory is owned by this user, its `<pid>` is not a running process and its
//!   `flock` is free (a live owner holds it, even in another PID namespace).
//! * [`unpack`]: every file created with `O_CREAT | O_EXCL | O_NOFOLLOW` (never through an
//!   existing file or link), every directory by `mkdir` of one component at a time (an existing
//!   component must be a real directory, not a link), inflated bytes counted as they are
//!   written against [`UnpackLimits`].

use std::fs::File;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// Limits of unpacking an FMU. The defaults are far above what real FMUs need (hydroarm's
/// own: at most 3 entries, 1.2 MB inflated, a compression ratio of 19.9:1, a 237 kB
/// `modelDescription.xml` with 375 variables, `scripts/fmu_sizes.py`; FMUs of other tools with
/// binaries for several platforms are larger) and far below what hurts a machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnpackLimits {
    /// Largest inflated size of one entry, bytes (default 256 MiB).
    pub max_entry: u64,
    /// Largest inflated size of all entries together, bytes (default 512 MiB), counted on
    /// the bytes actually inflated: unpacking stops at this budget, not after it.
    pub max_total: u64,
    /// Largest number of entries (default 10,000).
    pub max_entries: usize,
    /// Largest ratio of inflated to compressed size of one entry (default 200) ...
    pub max_ratio: u64,
    /// ... once the entry has inflated beyond this many bytes (default 1 MiB).
    pub ratio_floor: u64,
    /// Largest `modelDescription.xml`, bytes (default 16 MiB).
    pub max_model_description: u64,
    /// Largest number of `<ScalarVariable>` elements (default 100,000).
    pub max_variables: usize,
    /// Deepest element nesting of `modelDescription.xml` (default 64).
    pub max_xml_depth: usize,
}

impl Default for UnpackLimits {
    fn default() -> Self {
        UnpackLimits {
            max_entry: 256 << 20,
            max_total: 512 << 20,
            max_entries: 10_000,
            max_ratio: 200,
            ratio_floor: 1 << 20,
            max_model_description: 16 << 20,
            max_variables: 100_000,
            max_xml_depth: 64,
        }
    }
}

/// The name prefix of the unpack directories.
pub const PREFIX: &str = "hydroarm-fmu-";
/// Length of the random suffix, characters of `[a-z0-9]` (62 bits).
const SUFFIX_LEN: usize = 12;

/// A fresh private directory, removed (with everything in it) when dropped.
#[derive(Debug)]
pub struct UnpackDir {
    path: PathBuf,
    // Holds the flock that tells `clean_stale` of other processes that the owner is alive.
    _lock: File,
}

impl UnpackDir {
    /// Creates `<parent>/hydroarm-fmu-<pid>-<random>` with mode 0700, refusing any existing path.
    pub fn create_in(parent: &Path) -> Result<UnpackDir, String> {
        let mut last = String::new();
        for _ in 0..16 {
            let path = parent.join(format!("{PREFIX}{}-{}", std::process::id(), random_suffix()?));
            match make_private_dir(&path) {
                Ok(lock) => return Ok(UnpackDir { path, _lock: lock }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = format!("{} exists", path.display()),
                Err(e) => return Err(format!("cannot create the unpack directory {}: {e}", path.display())),
            }
        }
        Err(format!("cannot create a fresh unpack directory in {}: 16 random names were taken (last: {last})", parent.display()))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for UnpackDir {
    fn drop(&mut self) {
        // std's remove_dir_all does not follow symbolic links (only removes them).
        let _ = std::fs::remove_dir_all(&self.path);
    }
}

/// `mkdir(path, 0700)` (fails if anything exists at `path`), then checks through a handle
/// opened without following links that it is a directory owned by this user, sets its mode
/// to exactly 0700 (whatever the umask) and takes an exclusive `flock` on it.
fn make_private_dir(path: &Path) -> std::io::Result<File> {
    use std::os::unix::fs::{DirBuilderExt, MetadataExt, OpenOptionsExt, PermissionsExt};
    std::fs::DirBuilder::new().mode(0o700).create(path)?;
    let dir = std::fs::OpenOptions::new().read(true).custom_flags(libc::O_DIRECTORY | libc::O_NOFOLLOW | libc::O_CLOEXEC).open(path)?;
    let meta = dir.metadata()?;
    // SAFETY: geteuid has no preconditions.
    let me = unsafe { libc::geteuid() };
    if !meta.is_dir() || meta.uid() != me {
        return Err(std::io::Error::other(format!("{} is not a directory owned by uid {me}", path.display())));
    }
    dir.set_permissions(std::fs::Permissions::from_mode(0o700))?;
    lock(&dir)?;
    Ok(dir)
}

/// `flock(LOCK_EX | LOCK_NB)`: `Ok` when taken; never blocks.
fn lock(f: &File) -> std::io::Result<()> {
    use std::os::fd::AsRawFd;
    // SAFETY: a valid open file descriptor.
    if unsafe { libc::flock(f.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}

/// 12 characters of `[a-z0-9]` from `/dev/urandom`.
fn random_suffix() -> Result<String, String> {
    const ALPHABET: &[u8; 36] = b"abcdefghijklmnopqrstuvwxyz0123456789";
    let mut bytes = [0u8; 64];
    File::open("/dev/urandom")
        .and_then(|mut f| f.read_exact(&mut bytes))
        .map_err(|e| format!("cannot read /dev/urandom for a random directory name: {e}"))?;
    // Rejection sampling: bytes >= 252 would bias the first characters.
    let s: String = bytes.iter().filter(|&&b| b < 252).take(SUFFIX_LEN).map(|&b| ALPHABET[(b % 36) as usize] as char).collect();
    if s.len() < SUFFIX_LEN {
        return Err("/dev/urandom gave too few usable bytes".into());
    }
    Ok(s)
}

/// The `<pid>` of a name `hydroarm-fmu-<pid>-<12 [a-z0-9]>`, `None` for any other name.
pub fn stale_name_pid(name: &str) -> Option<u32> {
    let rest = name.strip_prefix(PREFIX)?;
    let (pid, suffix) = rest.split_once('-')?;
    let digits = !pid.is_empty() && pid.len() <= 10 && pid.bytes().all(|b| b.is_ascii_digit()) && !pid.starts_with('0');
    let suffix_ok = suffix.len() == SUFFIX_LEN && suffix.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit());
    if digits && suffix_ok {
        pid.parse().ok()
    } else {
        None
    }
}

/// Whether process `pid` exists (`kill(pid, 0)`: only "no such process" counts as dead).
fn process_alive(pid: u32) -> bool {
    let Ok(p) = libc::pid_t::try_from(pid) else { return false };
    if p <= 0 {
        return true;
    }
    // SAFETY: signal 0 only checks for existence and permission.
    let r = unsafe { libc::kill(p, 0) };
    r == 0 || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
}

/// Removes the unpack directories in `parent` that killed processes of this user left:
/// names of the exact pattern `hydroarm-fmu-<pid>-<12 [a-z0-9]>`, real directories (not
/// links) owned by this user, `<pid>` not a running process, and their `flock` free. Returns
/// the removed paths. Anything else is left alone.
pub fn clean_stale(parent: &Path) -> Vec<PathBuf> {
    use std::os::unix::fs::{MetadataExt, OpenOptionsExt};
    let mut removed = Vec::new();
    let Ok(list) = std::fs::read_dir(parent) else { return removed };
    // SAFETY: geteuid has no preconditions.
    let me = unsafe { libc::geteuid() };
    for entry in list.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(stale_name_pid) else { continue };
        if pid == std::process::id() || process_alive(pid) {
            continue;
        }
        let path = entry.path();
        let Ok(meta) = std::fs::symlink_metadata(&path) else { continue };
        if !meta.file_type().is_dir() || meta.uid() != me {
            continue;
        }
        let Ok(dir) = std::fs::OpenOptions::new().read(true).custom_flags(libc::O_DIRECTORY | libc::O_NOFOLLOW | libc::O_CLOEXEC).open(&path) else {
            continue;
        };
        match dir.metadata() {
            Ok(m) if m.is_dir() && m.uid() == me && m.ino() == meta.ino() && m.dev() == meta.dev() => {}
            _ => continue,
        }
        if lock(&dir).is_err() {
            continue;
        }
        if std::fs::remove_dir_all(&path).is_ok() {
            removed.push(path);
        }
    }
    removed
}

/// What [`unpack`] wrote.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Unpacked {
    pub files: usize,
    /// Inflated bytes written to disk.
    pub bytes: u64,
}

/// `name` as a relative path of normal components, or `None` if it is absolute, has a
/// drive or root prefix, a `..` component, a backslash or a NUL.
pub(crate) fn safe_relative_path(name: &str) -> Option<PathBuf> {
    if name.is_empty() || name.contains('\\') || name.contains('\0') || name.starts_with('/') {
        return None;
    }
    let mut out = PathBuf::new();
    for part in name.split('/') {
        match part {
            "" | "." => {}
            ".." => return None,
            p if p.contains(':') => return None,
            p => out.push(p),
        }
    }
    (!out.as_os_str().is_empty()).then_some(out)
}

/// Creates `dir/relative` one component at a time with mode 0700; an existing component
/// must be a real directory (a link is refused).
fn make_dirs(dir: &Path, relative: &Path) -> Result<(), String> {
    use std::os::unix::fs::DirBuilderExt;
    let mut at = dir.to_path_buf();
    for c in relative.components() {
        at.push(c);
        match std::fs::DirBuilder::new().mode(0o700).create(&at) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let m = std::fs::symlink_metadata(&at).map_err(|e| format!("cannot inspect {}: {e}", at.display()))?;
                if !m.file_type().is_dir() {
                    return Err(format!("{} exists and is not a directory (a link or a file): refused", at.display()));
                }
            }
            Err(e) => return Err(format!("cannot create {}: {e}", at.display())),
        }
    }
    Ok(())
}

/// Extracts the zip archive `fmu` into the existing directory `dir` (which should be fresh
/// and private, see [`UnpackDir`]) entry by entry. Refused, each with a message naming the
/// entry and the limit: more entries than `limits.max_entries`, two entries that name the
/// same path (also after removing `./` and empty components, and ignoring ASCII case, which
/// aliases on case-insensitive file systems), an entry path that is absolute or has `..`, a
/// symbolic-link entry, a file that already exists (never overwritten, never followed), an
/// entry inflating beyond `max_entry`, beyond `max_ratio` times its compressed size once
/// past `ratio_floor`, or the archive beyond `max_total` in all; the inflated bytes are
/// counted as they are written and writing stops at the first byte beyond a limit.
pub fn unpack(fmu: &Path, dir: &Path, limits: &UnpackLimits) -> Result<Unpacked, String> {
    use std::os::unix::fs::OpenOptionsExt;
    let file = File::open(fmu).map_err(|e| format!("cannot open: {e}"))?;
    let archive_len = file.metadata().map(|m| m.len()).unwrap_or(u64::MAX);
    let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("not a valid zip archive: {e}"))?;
    if archive.len() > limits.max_entries {
        return Err(format!("{} entries, more than the limit of {} entries", archive.len(), limits.max_entries));
    }
    // Names first: duplicates and unsafe paths are refused before anything is written. The
    // names come from the central directory's own records: the zip reader keeps one entry
    // per name, so an exact duplicate is invisible through it.
    let names = central_directory_names(fmu, archive.central_directory_start(), limits.max_entries)?;
    let mut seen = std::collections::HashMap::new();
    for raw in &names {
        let relative = safe_relative_path(raw).ok_or_else(|| format!("unsafe entry path \"{raw}\" (absolute or with '..')"))?;
        let key = relative.to_string_lossy().to_ascii_lowercase();
        if let Some(prev) = seen.insert(key, raw.clone()) {
            return Err(format!("duplicate entry \"{raw}\" (the same path as entry \"{prev}\", ignoring ./ and case): refused"));
        }
    }
    if names.len() != archive.len() {
        return Err(format!("the central directory has {} records but the archive reads as {} entries: refused", names.len(), archive.len()));
    }
    let mut declared = 0u64;
    for i in 0..archive.len() {
        let entry = archive.by_index_raw(i).map_err(|e| format!("corrupted entry {i}: {e}"))?;
        if !entry.is_dir() {
            declared = declared.saturating_add(entry.size());
        }
    }
    if declared > limits.max_total {
        return Err(format!("the entries declare {declared} bytes in total, more than the limit of {} bytes", limits.max_total));
    }
    let mut written = Unpacked::default();
    let mut buf = vec![0u8; 64 << 10];
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(|e| format!("corrupted entry {i}: {e}"))?;
        let raw = entry.name().to_string();
        let relative = safe_relative_path(&raw).ok_or_else(|| format!("unsafe entry path \"{raw}\" (absolute or with '..')"))?;
        if entry.is_symlink() || entry.unix_mode().is_some_and(|m| m & 0o170000 == 0o120000) {
            return Err(format!("entry \"{raw}\" is a symbolic link"));
        }
        if entry.is_dir() {
            make_dirs(dir, &relative)?;
            continue;
        }
        if entry.size() > limits.max_entry {
            return Err(format!("entry \"{raw}\" declares {} bytes, more than the limit of {} bytes per entry", entry.size(), limits.max_entry));
        }
        if let Some(parent) = relative.parent() {
            make_dirs(dir, parent)?;
        }
        let target = dir.join(&relative);
        let mut out = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .mode(0o600)
            .custom_flags(libc::O_NOFOLLOW | libc::O_CLOEXEC)
            .open(&target)
            .map_err(|e| format!("cannot create {} (an existing file or link is never written through): {e}", target.display()))?;
        let ratio_cap = limits.max_ratio.saturating_mul(entry.compressed_size().min(archive_len)).max(limits.ratio_floor);
        let mut n = 0u64;
        loop {
            let k = entry.read(&mut buf).map_err(|e| format!("corrupted entry \"{raw}\": {e}"))?;
            if k == 0 {
                break;
            }
            // Only as many bytes as every limit still allows are written.
            let allowed = limits.max_entry.min(ratio_cap).saturating_sub(n).min(limits.max_total.saturating_sub(written.bytes + n));
            let take = (k as u64).min(allowed) as usize;
            out.write_all(&buf[..take]).map_err(|e| format!("cannot write {}: {e}", target.display()))?;
            n += take as u64;
            if take < k {
                let why = if written.bytes + n >= limits.max_total {
                    format!("the archive inflates beyond the limit of {} bytes in total", limits.max_total)
                } else if n >= limits.max_entry {
                    format!("it inflates beyond the limit of {} bytes per entry", limits.max_entry)
                } else {
                    format!(
                        "it inflates beyond {} times its compressed size of {} bytes (the compression-ratio limit, applied beyond {} bytes)",
                        limits.max_ratio,
                        entry.compressed_size(),
                        limits.ratio_floor
                    )
                };
                return Err(format!("entry \"{raw}\" refused after {n} bytes: {why}"));
            }
        }
        written.bytes += n;
        written.files += 1;
    }
    Ok(written)
}

/// The names of the central-directory records of the zip file `path` from offset `start`
/// (at most `max` + 1 records are read).
fn central_directory_names(path: &Path, start: u64, max: usize) -> Result<Vec<String>, String> {
    use std::io::{BufReader, Seek, SeekFrom};
    let mut f = BufReader::new(File::open(path).map_err(|e| format!("cannot open: {e}"))?);
    f.seek(SeekFrom::Start(start)).map_err(|e| format!("cannot read the central directory: {e}"))?;
    let mut names = Vec::new();
    let mut head = [0u8; 46];
    while names.len() <= max {
        if f.read_exact(&mut head).is_err() || head[..4] != [0x50, 0x4b, 0x01, 0x02] {
            break;
        }
        let u16_at = |i: usize| u16::from_le_bytes([head[i], head[i + 1]]) as usize;
        let (n, extra, comment) = (u16_at(28), u16_at(30), u16_at(32));
        let mut name = vec![0u8; n];
        f.read_exact(&mut name).map_err(|e| format!("truncated central directory: {e}"))?;
        f.seek_relative((extra + comment) as i64).map_err(|e| format!("truncated central directory: {e}"))?;
        names.push(String::from_utf8_lossy(&name).into_owned());
    }
    if names.len() > max {
        return Err(format!("more than the limit of {max} entries in the central directory"));
    }
    Ok(names)
}

/// Reads `path` (a file in a fresh unpack directory) as UTF-8 text of at most `max` bytes,
/// without following a link.
pub(crate) fn read_limited(path: &Path, max: u64) -> Result<String, String> {
    use std::os::unix::fs::OpenOptionsExt;
    let f = std::fs::OpenOptions::new().read(true).custom_flags(libc::O_NOFOLLOW | libc::O_CLOEXEC).open(path).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    f.take(max + 1).read_to_end(&mut bytes).map_err(|e| e.to_string())?;
    if bytes.len() as u64 > max {
        return Err(format!("larger than the limit of {max} bytes"));
    }
    String::from_utf8(bytes).map_err(|e| format!("not UTF-8: {e}"))
}
