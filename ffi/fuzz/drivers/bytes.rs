//! Reading fuzz input: bytes become choices, numbers, lengths and NULLs.

/// A cursor over the input; past the end it reads zeros.
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    /// A cursor at the start of `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Self { data, pos: 0 }
    }
    /// The next byte (0 past the end).
    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    /// Four bytes, little-endian.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    /// Whether the input is used up.
    pub fn done(&self) -> bool {
        self.pos >= self.data.len()
    }
    /// A number: half of the time moderate (−4 … 4 in steps of 1/32, values
    /// that pass validation and reach the numerics), else raw IEEE bits (NaN,
    /// ±inf, subnormals, huge).
    pub fn f64(&mut self) -> f64 {
        if self.u8() & 1 == 0 {
            (self.u8() as f64 - 128.0) / 32.0
        } else {
            let mut b = [0u8; 8];
            for x in b.iter_mut() {
                *x = self.u8();
            }
            f64::from_bits(u64::from_le_bytes(b))
        }
    }
    /// `L` numbers.
    pub fn vec<const L: usize>(&mut self) -> [f64; L] {
        core::array::from_fn(|_| self.f64())
    }
    /// The length to pass for an array of `l`: right 7 times in 8.
    pub fn len(&mut self, l: usize) -> usize {
        let b = self.u8();
        if b & 7 == 7 {
            (b >> 3) as usize
        } else {
            l
        }
    }
    /// NULL 1 time in 16.
    pub fn null(&mut self) -> bool {
        self.u8() & 15 == 15
    }
    /// An index below `n` (0 for `n` = 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            self.u8() as usize % n
        }
    }
    /// Overwrites one 4- or 8-byte word of a plain-data struct with input bytes.
    ///
    /// # Safety
    /// Every bit pattern of `T` must be valid (true of every input struct of
    /// the ABI: numbers, `Code`s and `uint8_t` flags).
    pub unsafe fn perturb<T>(&mut self, s: &mut T) {
        let n = core::mem::size_of::<T>();
        let wide = self.u8() & 1 == 0;
        let w = if wide { 8 } else { 4 };
        let at = self.below(n / w) * w;
        let p = (s as *mut T).cast::<u8>();
        if wide && self.u8() & 1 == 0 {
            // A moderate number (most fields are doubles).
            let v = self.f64().to_le_bytes();
            for (k, x) in v.iter().enumerate() {
                unsafe { p.add(at + k).write(*x) };
            }
        } else {
            for k in 0..w {
                let x = self.u8();
                unsafe { p.add(at + k).write(x) };
            }
        }
    }
}
