//! The record store of one output directory: append-only segment files with an in-memory index.
//!
//! **Files.** `<out>/.cache/records-NNN.seg`, each a sequence of frames
//! `magic "PCR1" · payload length (u32 LE) · key (16 bytes) · blake3(key ‖ payload)[..16] ·
//! payload`, the payload being a record as [`super::cache`] encodes it. A process appends to one
//! segment it holds an exclusive `flock` on (the first existing segment no other process holds,
//! else a new one), one `write` per frame as each point finishes; so the shards of a run and the
//! isolated children of a point write side by side, each into its own segment, and the number of
//! segments is bounded by the number of writers that ran at the same time.
//!
//! **Opening** scans every segment once and indexes key → (segment, offset, length); a later
//! frame of a key wins (`--force` appends a new one). A frame cut short by a kill at any instant
//! — the torn tail of a segment no live process writes — ends the scan of that segment with a
//! warning naming the file and the offset, and is truncated away before that segment is appended
//! to again. A frame whose checksum does not match (an edited or corrupt record) is ignored with a
//! warning, and its point is recomputed.
//!
//! **The layout of one file per record** (`.cache/<key>.json`) is read as well: a key not in any
//! segment is looked up there. New records always go to a segment.

use std::collections::{HashMap, HashSet};
use std::fs::{File, OpenOptions, TryLockError};
use std::io::{BufReader, Read, Write};
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use super::cache::{self, PointRecord};
use crate::error::{Error, Result};

const MAGIC: &[u8; 4] = b"PCR1";
/// Magic, length, key, checksum.
const HEADER: usize = 4 + 4 + 16 + 16;

/// A record's place in a segment.
#[derive(Debug, Clone, Copy)]
struct Loc {
    segment: u32,
    offset: u64,
    len: u32,
}

/// One segment file as scanned.
struct Segment {
    path: PathBuf,
    file: Arc<File>,
    /// End of the last whole frame read (where appending continues after a torn tail).
    valid_end: u64,
}

/// This process's segment to append to.
struct Writer {
    segment: u32,
    file: File,
    end: u64,
}

struct State {
    segments: Vec<Segment>,
    index: HashMap<[u8; 16], Loc>,
    writer: Option<Writer>,
}

/// The records of one output directory (see the module docs).
pub struct Store {
    out: PathBuf,
    state: Mutex<State>,
    /// Keys that have a record file of the one-file-per-record layout.
    legacy: HashSet<[u8; 16]>,
}

impl Store {
    /// Opens (scans) the store of `out`; creates nothing until the first [`Store::put`].
    pub fn open(out: &Path) -> Store {
        Store::open_scanning(out, true)
    }

    /// Opens the store of `out` to append records only (an isolated child): no segment is
    /// scanned but the one it takes to append to.
    pub fn open_for_append(out: &Path) -> Store {
        Store::open_scanning(out, false)
    }

    fn open_scanning(out: &Path, all: bool) -> Store {
        let dir = cache::cache_dir(out);
        let mut names: Vec<String> = Vec::new();
        let mut legacy = HashSet::new();
        for entry in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if segment_number(&name).is_some() {
                names.push(name);
            } else if let Some(key) = name.strip_suffix(".json").and_then(key_bytes) {
                legacy.insert(key);
            }
        }
        names.sort_by_key(|n| segment_number(n));
        let mut state = State { segments: Vec::new(), index: HashMap::new(), writer: None };
        for name in names {
            let path = dir.join(name);
            let Ok(file) = File::open(&path) else { continue };
            let seg = state.segments.len() as u32;
            let valid_end = if all { scan(&path, &file, seg, 0, &mut state.index) } else { 0 };
            state.segments.push(Segment { path, file: Arc::new(file), valid_end });
        }
        Store { out: out.to_path_buf(), state: Mutex::new(state), legacy }
    }

    /// Number of records indexed in segments.
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.lock().index.len()
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The record of `key`, if there is one whose artefact files all still exist.
    pub fn get(&self, key: &str) -> Option<PointRecord> {
        self.read(key, cache::decode_framed, cache::decode, |r| &r.artefact_files)
    }

    /// The computation time of the record of `key`, if there is one whose artefact files all
    /// still exist: the cache check, which leaves the record's tables undecoded.
    pub fn seconds_of(&self, key: &str) -> Option<f64> {
        self.read(key, cache::summary_framed, cache::summary, |s| &s.artefact_files).map(|s| s.seconds)
    }

    /// What `framed` (a segment's payload) or `whole` (a record file) decodes of the record of
    /// `key`, if its `artefacts` all exist.
    fn read<T>(
        &self,
        key: &str,
        framed: fn(&[u8], &str) -> std::result::Result<T, String>,
        whole: fn(&[u8], &str) -> std::result::Result<T, String>,
        artefacts: fn(&T) -> &[String],
    ) -> Option<T> {
        let k = key_bytes(key)?;
        let found = {
            let st = self.lock();
            st.index.get(&k).map(|loc| (*loc, Arc::clone(&st.segments[loc.segment as usize].file)))
        };
        let rec = match found {
            Some((loc, file)) => {
                let mut payload = vec![0; loc.len as usize];
                file.read_exact_at(&mut payload, loc.offset + HEADER as u64).ok()?;
                decoded(framed(&payload, key), || {
                    let st = self.lock();
                    format!("{} at byte {}", st.segments[loc.segment as usize].path.display(), loc.offset)
                })?
            }
            None if self.legacy.contains(&k) => {
                let path = cache::cache_dir(&self.out).join(format!("{key}.json"));
                let bytes = std::fs::read(&path).ok()?;
                decoded(whole(&bytes, key), || path.display().to_string())?
            }
            None => return None,
        };
        artefacts(&rec).iter().all(|f| self.out.join(f).is_file()).then_some(rec)
    }

    /// Appends a record to this process's segment (one `write`; a kill leaves a torn tail at
    /// worst, which the next open ignores).
    pub fn put(&self, rec: &PointRecord) -> Result<()> {
        let key = key_bytes(&rec.key).ok_or_else(|| Error::Other(format!("malformed cache key `{}`", rec.key)))?;
        let payload = cache::encode(rec).map_err(|e| Error::Other(format!("encoding a point record: {e}")))?;
        let frame = frame(&key, &payload)?;
        let mut guard = self.lock();
        if guard.writer.is_none() {
            let w = self.take_segment(&mut guard)?;
            guard.writer = Some(w);
        }
        let st = &mut *guard;
        let w = st.writer.as_mut().expect("just set");
        if let Err(e) = w.file.write_all(&frame) {
            // A partial frame (full disk) is cut off again, so later frames stay readable.
            let _ = w.file.set_len(w.end);
            return Err(Error::io(&st.segments[w.segment as usize].path, e));
        }
        let loc = Loc { segment: w.segment, offset: w.end, len: payload.len() as u32 };
        w.end += frame.len() as u64;
        st.index.insert(key, loc);
        Ok(())
    }

    /// Picks the segment this process appends to: the first one no other process holds (its
    /// torn tail cut off), else a new one.
    fn take_segment(&self, st: &mut State) -> Result<Writer> {
        for (i, seg) in st.segments.iter().enumerate() {
            let Ok(file) = OpenOptions::new().read(true).write(true).open(&seg.path) else { continue };
            if file.try_lock().is_err() {
                continue; // held by another writer (or the file system has no locks: take a new one)
            }
            // Frames another process appended since the scan (it has finished) become visible.
            let end = scan(&seg.path, &file, i as u32, seg.valid_end, &mut st.index);
            file.set_len(end).map_err(|e| Error::io(&seg.path, e))?;
            let mut file = file;
            std::io::Seek::seek(&mut file, std::io::SeekFrom::Start(end)).map_err(|e| Error::io(&seg.path, e))?;
            return Ok(Writer { segment: i as u32, file, end });
        }
        let dir = cache::cache_dir(&self.out);
        std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
        let mut n = st.segments.iter().filter_map(|s| segment_number(&s.path.file_name()?.to_string_lossy())).max();
        loop {
            let next = n.map_or(0, |n| n + 1);
            let path = dir.join(segment_name(next));
            match OpenOptions::new().read(true).append(true).create_new(true).open(&path) {
                Ok(file) => {
                    let _ = file.try_lock();
                    let read = File::open(&path).map_err(|e| Error::io(&path, e))?;
                    st.segments.push(Segment { path, file: Arc::new(read), valid_end: 0 });
                    return Ok(Writer { segment: st.segments.len() as u32 - 1, file, end: 0 });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => n = Some(next),
                Err(e) => return Err(Error::io(&path, e)),
            }
        }
    }

    /// Indexes the frames other processes (isolated children) appended to segments since they
    /// were scanned, and segments created since.
    pub fn catch_up(&self) {
        let mut st = self.lock();
        let st = &mut *st;
        let mine = st.writer.as_ref().map(|w| w.segment);
        for (i, seg) in st.segments.iter_mut().enumerate() {
            if Some(i as u32) != mine {
                seg.valid_end = scan(&seg.path, &seg.file, i as u32, seg.valid_end, &mut st.index);
            }
        }
        let dir = cache::cache_dir(&self.out);
        let known: HashSet<PathBuf> = st.segments.iter().map(|s| s.path.clone()).collect();
        let mut new: Vec<PathBuf> = std::fs::read_dir(&dir)
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| e.path())
            .filter(|p| {
                !known.contains(p) && p.file_name().is_some_and(|n| segment_number(&n.to_string_lossy()).is_some())
            })
            .collect();
        new.sort();
        for path in new {
            let Ok(file) = File::open(&path) else { continue };
            let seg = st.segments.len() as u32;
            let valid_end = scan(&path, &file, seg, 0, &mut st.index);
            st.segments.push(Segment { path, file: Arc::new(file), valid_end });
        }
    }
}

/// The record, or `None` with a warning naming where it is (`what`) and why it is not used.
fn decoded<T>(r: std::result::Result<T, String>, what: impl FnOnce() -> String) -> Option<T> {
    r.map_err(|why| eprintln!("warning: ignoring cache record {}: {why}; the point is recomputed", what())).ok()
}

fn segment_name(n: u32) -> String {
    format!("records-{n:03}.seg")
}

fn segment_number(name: &str) -> Option<u32> {
    name.strip_prefix("records-")?.strip_suffix(".seg")?.parse().ok()
}

/// The 16 bytes of a 32-hex-digit key.
fn key_bytes(key: &str) -> Option<[u8; 16]> {
    let b = key.as_bytes();
    if b.len() != 32 {
        return None;
    }
    let mut out = [0u8; 16];
    for (i, pair) in b.chunks(2).enumerate() {
        out[i] = u8::from_str_radix(std::str::from_utf8(pair).ok()?, 16).ok()?;
    }
    Some(out)
}

fn frame_checksum(key: &[u8; 16], payload: &[u8]) -> [u8; 16] {
    let mut h = blake3::Hasher::new();
    h.update(key);
    h.update(payload);
    let mut out = [0u8; 16];
    out.copy_from_slice(&h.finalize().as_bytes()[..16]);
    out
}

fn frame(key: &[u8; 16], payload: &[u8]) -> Result<Vec<u8>> {
    let len = u32::try_from(payload.len()).map_err(|_| Error::Other("a point record over 4 GiB".into()))?;
    let mut f = Vec::with_capacity(HEADER + payload.len());
    f.extend_from_slice(MAGIC);
    f.extend_from_slice(&len.to_le_bytes());
    f.extend_from_slice(key);
    f.extend_from_slice(&frame_checksum(key, payload));
    f.extend_from_slice(payload);
    Ok(f)
}

/// Indexes the whole frames of `file` from byte `from`; returns the end of the last whole frame.
/// A torn or unreadable tail is reported when no live process holds the segment (a writer's
/// frame in flight is not torn).
fn scan(path: &Path, file: &File, segment: u32, from: u64, index: &mut HashMap<[u8; 16], Loc>) -> u64 {
    let Ok(mut clone) = file.try_clone() else { return from };
    if std::io::Seek::seek(&mut clone, std::io::SeekFrom::Start(from)).is_err() {
        return from;
    }
    let size = file.metadata().map(|m| m.len()).unwrap_or(0);
    let mut r = BufReader::with_capacity(1 << 16, clone);
    let mut at = from;
    let mut header = [0u8; HEADER];
    let mut payload = Vec::new();
    let torn = loop {
        if at >= size {
            break None;
        }
        if r.read_exact(&mut header).is_err() {
            break Some("a record cut short");
        }
        if &header[..4] != MAGIC {
            break Some("bytes that are not a record");
        }
        let len = u32::from_le_bytes(header[4..8].try_into().expect("4 bytes"));
        if at + (HEADER as u64) + u64::from(len) > size {
            break Some("a record cut short");
        }
        payload.resize(len as usize, 0);
        if r.read_exact(&mut payload).is_err() {
            break Some("a record cut short");
        }
        let key: [u8; 16] = header[8..24].try_into().expect("16 bytes");
        if frame_checksum(&key, &payload)[..] == header[24..40] {
            index.insert(key, Loc { segment, offset: at, len });
        } else {
            eprintln!(
                "warning: ignoring cache record {} at byte {at}: its checksum does not match its content (edited or \
                 corrupt); the point is recomputed",
                path.display()
            );
        }
        at += HEADER as u64 + u64::from(len);
    };
    if let Some(what) = torn {
        if !held_by_other(path) {
            eprintln!(
                "warning: {}: ignoring {} bytes from byte {at} ({what}, from a run that was killed); their points \
                 are recomputed",
                path.display(),
                size - at
            );
        }
    }
    at
}

/// Whether another process holds `path`'s writer lock.
fn held_by_other(path: &Path) -> bool {
    let Ok(f) = File::open(path) else { return false };
    matches!(f.try_lock_shared(), Err(TryLockError::WouldBlock))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kind::Row;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("polycmc-store-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn key(i: usize) -> String {
        format!("{i:032x}")
    }

    fn record(i: usize) -> PointRecord {
        PointRecord {
            key: key(i),
            point_id: format!("p{i}"),
            seconds: 0.5,
            tables: vec![("t".into(), vec![Row::new().float("x", i as f64 / 7.0).int("i", i as i64)])],
            artefact_files: vec![],
        }
    }

    fn x_of(r: &PointRecord) -> f64 {
        match r.tables[0].1[0].0[0].1 {
            crate::kind::Value::Float(x) => x,
            ref v => panic!("{v:?}"),
        }
    }

    fn segments(out: &Path) -> Vec<PathBuf> {
        let mut v: Vec<PathBuf> =
            std::fs::read_dir(cache::cache_dir(out)).unwrap().map(|e| e.unwrap().path()).collect();
        v.sort();
        v
    }

    /// Records come back bit-exactly after a reopen, all in one segment file; a later record
    /// of a key wins.
    #[test]
    fn records_survive_a_reopen_in_one_segment() {
        let out = scratch("reopen");
        let s = Store::open(&out);
        for i in 0..500 {
            s.put(&record(i)).unwrap();
        }
        s.put(&PointRecord { seconds: 2.0, ..record(7) }).unwrap();
        drop(s);
        let s = Store::open(&out);
        assert_eq!(s.len(), 500);
        for i in 0..500 {
            let r = s.get(&key(i)).unwrap();
            assert_eq!(x_of(&r).to_bits(), (i as f64 / 7.0).to_bits());
        }
        assert_eq!(s.get(&key(7)).unwrap().seconds, 2.0, "the later record wins");
        assert!(s.get(&key(999)).is_none());
        assert_eq!(segments(&out).len(), 1, "{:?}", segments(&out));
        let _ = std::fs::remove_dir_all(&out);
    }

    /// A frame cut short (a kill mid-write) is ignored and cut off before the next append; a
    /// frame whose bytes were changed is ignored; the other records stay.
    #[test]
    fn torn_and_corrupt_frames_are_ignored() {
        let out = scratch("torn");
        let s = Store::open(&out);
        for i in 0..3 {
            s.put(&record(i)).unwrap();
        }
        drop(s);
        let seg = segments(&out).remove(0);
        let whole = std::fs::read(&seg).unwrap();
        let last = frame(&key_bytes(&key(3)).unwrap(), &cache::encode(&record(3)).unwrap()).unwrap();
        for cut in [1, HEADER - 1, HEADER + 5, last.len() - 1] {
            let mut torn = whole.clone();
            torn.extend_from_slice(&last[..cut]);
            std::fs::write(&seg, &torn).unwrap();
            let s = Store::open(&out);
            assert_eq!(s.len(), 3, "cut at {cut}");
            s.put(&record(4)).unwrap();
            drop(s);
            assert_eq!(std::fs::metadata(&seg).unwrap().len() as usize, whole.len() + frame_len(4), "cut at {cut}");
            let s = Store::open(&out);
            assert!(s.get(&key(4)).is_some() && s.get(&key(3)).is_none(), "cut at {cut}");
            std::fs::write(&seg, &whole).unwrap();
        }
        // Flip one byte inside the second record's payload.
        let mut edited = whole.clone();
        let second = frame_len(0) + HEADER + 10;
        edited[second] ^= 1;
        std::fs::write(&seg, &edited).unwrap();
        let s = Store::open(&out);
        assert!(s.get(&key(0)).is_some() && s.get(&key(1)).is_none() && s.get(&key(2)).is_some());
        let _ = std::fs::remove_dir_all(&out);
    }

    fn frame_len(i: usize) -> usize {
        HEADER + cache::encode(&record(i)).unwrap().len()
    }

    /// Records of the one-file-per-record layout are read; an edited one is not trusted.
    #[test]
    fn record_files_of_the_older_layout_are_read() {
        let out = scratch("legacy");
        let dir = cache::cache_dir(&out);
        std::fs::create_dir_all(&dir).unwrap();
        for i in 0..2 {
            std::fs::write(dir.join(format!("{}.json", key(i))), cache::encode(&record(i)).unwrap()).unwrap();
        }
        let text = std::fs::read_to_string(dir.join(format!("{}.json", key(1)))).unwrap();
        std::fs::write(dir.join(format!("{}.json", key(1))), text.replace("\"p1\"", "\"p9\"")).unwrap();
        let s = Store::open(&out);
        assert_eq!(x_of(&s.get(&key(0)).unwrap()).to_bits(), 0.0f64.to_bits());
        assert!(s.get(&key(1)).is_none(), "edited");
        s.put(&record(5)).unwrap();
        assert!(s.get(&key(5)).is_some());
        let _ = std::fs::remove_dir_all(&out);
    }

    /// Two writers at once (shards, an isolated child) append to segments of their own, and
    /// a reader catches up with what the other wrote.
    #[test]
    fn concurrent_writers_take_segments_of_their_own() {
        let out = scratch("writers");
        let (a, b) = (Store::open(&out), Store::open_for_append(&out));
        a.put(&record(0)).unwrap();
        b.put(&record(1)).unwrap();
        assert_eq!(segments(&out).len(), 2);
        assert!(a.get(&key(1)).is_none());
        a.catch_up();
        assert!(a.get(&key(1)).is_some());
        drop(b);
        let c = Store::open_for_append(&out);
        c.put(&record(2)).unwrap();
        assert_eq!(segments(&out).len(), 2, "a free segment is reused");
        let _ = std::fs::remove_dir_all(&out);
    }
}
