//! Byte encoding of FMU states (`fmi2SerializeFMUstate`): little-endian, length-prefixed,
//! with a magic header, a format version, the GUID and an FNV-1a checksum, so that truncated,
//! corrupted or foreign bytes are rejected before any of them is used.

/// Appends values to a byte buffer.
#[derive(Debug, Default)]
pub struct StateWriter {
    pub bytes: Vec<u8>,
}

impl StateWriter {
    pub fn u8(&mut self, x: u8) {
        self.bytes.push(x);
    }
    pub fn bool(&mut self, x: bool) {
        self.u8(x as u8);
    }
    pub fn u32(&mut self, x: u32) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    pub fn i32(&mut self, x: i32) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    /// Stores the bit pattern, so NaN payloads and signed zeros survive.
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        xs.iter().for_each(|&x| self.f64(x));
    }
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.bool(x.is_some());
        self.f64(x.unwrap_or(0.0));
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.bytes.extend_from_slice(b);
    }
    pub fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
}

/// Why bytes could not be read back as a state.
#[derive(Clone, Debug, PartialEq)]
pub struct StateError(pub String);

impl std::fmt::Display for StateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Reads values back in the order a [`StateWriter`] wrote them.
#[derive(Debug)]
pub struct StateReader<'a> {
    rest: &'a [u8],
}

impl<'a> StateReader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        StateReader { rest: bytes }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        if self.rest.len() < n {
            return Err(StateError(format!("state bytes end early (wanted {n} more, {} left)", self.rest.len())));
        }
        let (head, tail) = self.rest.split_at(n);
        self.rest = tail;
        Ok(head)
    }
    pub fn u8(&mut self) -> Result<u8, StateError> {
        Ok(self.take(1)?[0])
    }
    pub fn bool(&mut self) -> Result<bool, StateError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(StateError(format!("invalid boolean byte {b}"))),
        }
    }
    pub fn u32(&mut self) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn u64(&mut self) -> Result<u64, StateError> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    pub fn i32(&mut self) -> Result<i32, StateError> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// A length prefix, checked against what is left so a corrupted length cannot allocate.
    pub fn len(&mut self, element_size: usize) -> Result<usize, StateError> {
        let n = self.u64()?;
        let fits = usize::try_from(n).ok().and_then(|n| n.checked_mul(element_size)).is_some_and(|b| b <= self.rest.len());
        if !fits {
            return Err(StateError(format!("length {n} exceeds the remaining {} bytes", self.rest.len())));
        }
        Ok(n as usize)
    }
    pub fn f64s(&mut self) -> Result<Vec<f64>, StateError> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    /// Read exactly `out.len()` reals written by [`StateWriter::f64s`].
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<(), StateError> {
        let n = self.len(8)?;
        if n != out.len() {
            return Err(StateError(format!("expected {} reals, found {n}", out.len())));
        }
        out.iter_mut().try_for_each(|x| {
            *x = self.f64()?;
            Ok(())
        })
    }
    pub fn opt_f64(&mut self) -> Result<Option<f64>, StateError> {
        let some = self.bool()?;
        let x = self.f64()?;
        Ok(some.then_some(x))
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], StateError> {
        let n = self.len(1)?;
        self.take(n)
    }
    pub fn str(&mut self) -> Result<&'a str, StateError> {
        std::str::from_utf8(self.bytes()?).map_err(|_| StateError("string is not UTF-8".into()))
    }
    pub fn finish(&self) -> Result<(), StateError> {
        if self.rest.is_empty() {
            Ok(())
        } else {
            Err(StateError(format!("{} unexpected bytes after the state", self.rest.len())))
        }
    }
}

/// FNV-1a, 64 bit: cheap corruption detection (not a security measure).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

pub const MAGIC: &[u8; 16] = b"HYDROARMFMUSTATE";
pub const FORMAT_VERSION: u32 = 1;

/// Frame a payload: magic, format version, GUID, payload, checksum.
pub fn frame(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut w = StateWriter::default();
    w.bytes.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.str(guid);
    w.bytes(payload);
    w.u64(fnv1a64(payload));
    w.bytes
}

/// Check the frame written by [`frame`] and return its payload.
pub fn unframe<'a>(guid: &str, bytes: &'a [u8]) -> Result<&'a [u8], StateError> {
    let mut r = StateReader::new(bytes);
    if r.take(MAGIC.len()).ok() != Some(&MAGIC[..]) {
        return Err(StateError("not a hydroarm FMU state (bad magic)".into()));
    }
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(StateError(format!("state format version {version}, this FMU reads {FORMAT_VERSION}")));
    }
    let their_guid = r.str()?;
    if their_guid != guid {
        return Err(StateError(format!("state belongs to GUID {their_guid}, this FMU is {guid}")));
    }
    let payload = r.bytes()?;
    let sum = r.u64()?;
    r.finish()?;
    if sum != fnv1a64(payload) {
        return Err(StateError("state checksum mismatch (corrupted bytes)".into()));
    }
    Ok(payload)
}
