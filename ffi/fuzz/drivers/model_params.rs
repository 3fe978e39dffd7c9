//! Arbitrary arm parameters in both precisions (`ops.rs`: `arbitrary_model`).

use super::abi_calls::{f32_ops, f64_ops};
use super::bytes::Bytes;

/// Runs one input; returns how many ABI calls were made.
pub fn run(data: &[u8]) -> usize {
    let mut b = Bytes::new(data);
    if b.u8() & 1 == 0 {
        f64_ops::arbitrary_model(&mut b)
    } else {
        f32_ops::arbitrary_model(&mut b)
    }
}
