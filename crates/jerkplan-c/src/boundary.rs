//! The panic boundary and the checks every export makes before it touches a
//! caller's pointer (rustls-ffi `src/panic.rs` and `ffi.rs`, in miniature).
//!
//! Every export runs its body through [`guard`]: a panic becomes
//! `JP_PANIC`, a [`Failure`] becomes its status, and either one's message is
//! written into the caller's `msg` buffer, truncated and NUL-terminated.

use core::ffi::c_char;
use core::fmt::{self, Write};
use core::mem::size_of;
use std::panic::{catch_unwind, AssertUnwindSafe};

use jerkplan::motion::MAX_AXES;
use jerkplan::{Error, Field};

use crate::error::jp_error;

/// Why an export did not succeed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Failure {
    /// A typed error of the core, with its own code and message.
    Core(Error),
    /// An error of the binding: status and a fixed message.
    Binding(jp_error, &'static str),
    /// `JP_INVALID_ARGUMENT` about an integer argument, with its value.
    InvalidValue(&'static str, i64),
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Failure::Core(e)
    }
}

impl Failure {
    pub(crate) fn status(&self) -> jp_error {
        match self {
            Failure::Core(e) => jp_error::from_core(e),
            Failure::Binding(s, _) => *s,
            Failure::InvalidValue(..) => jp_error::JP_INVALID_ARGUMENT,
        }
    }

    /// `JP_NULL_POINTER` naming the argument.
    pub(crate) const fn null(what: &'static str) -> Self {
        Failure::Binding(jp_error::JP_NULL_POINTER, what)
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Core(e) => e.fmt(f),
            Failure::Binding(_, m) => f.write_str(m),
            Failure::InvalidValue(what, value) => write!(f, "{what} (got {value})"),
        }
    }
}

/// Runs an export's body behind the panic boundary; writes the message of
/// a failure (or an empty string on success) into `msg[..msg_len]`.
///
/// `msg` may be NULL or `msg_len` 0: then no message is written.
pub(crate) fn guard(
    msg: *mut c_char,
    msg_len: usize,
    body: impl FnOnce() -> Result<(), Failure>,
) -> jp_error {
    let result = catch_unwind(AssertUnwindSafe(body));
    // SAFETY: the caller of the export promises `msg` is NULL or valid for
    // `msg_len` bytes (documented on every export that takes one).
    let mut out = unsafe { MessageBuffer::new(msg, msg_len) };
    match result {
        Ok(Ok(())) => jp_error::JP_OK,
        Ok(Err(failure)) => {
            // Truncation is the buffer's business, not an error.
            let _ = write!(out, "{failure}");
            failure.status()
        }
        Err(payload) => {
            let text = payload
                .downcast_ref::<&str>()
                .copied()
                .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
                .unwrap_or("(no message)");
            let _ = write!(out, "panic caught at the jerkplan C boundary: {text}");
            // A payload whose destructor panics again must not unwind
            // into C.
            let _ = catch_unwind(AssertUnwindSafe(move || drop(payload)));
            jp_error::JP_PANIC
        }
    }
}

/// [`guard`] for exports without a message buffer.
pub(crate) fn guard_status(body: impl FnOnce() -> Result<(), Failure>) -> jp_error {
    guard(core::ptr::null_mut(), 0, body)
}

/// A caller's `char *msg, size_t msg_len`: always NUL-terminated (when
/// `msg_len > 0`), truncated at a UTF-8 character boundary.
pub(crate) struct MessageBuffer {
    ptr: *mut u8,
    /// Bytes available for text: `msg_len − 1` (one is kept for the NUL).
    room: usize,
    len: usize,
    full: bool,
}

impl MessageBuffer {
    /// Writes the terminating NUL at once, so the buffer holds a valid
    /// (empty) string whatever happens next.
    ///
    /// # Safety
    /// `msg` is NULL or valid for writes of `msg_len` bytes.
    pub(crate) unsafe fn new(msg: *mut c_char, msg_len: usize) -> Self {
        let usable = !msg.is_null() && msg_len > 0;
        if usable {
            // SAFETY: msg is valid for msg_len ≥ 1 bytes (contract above).
            unsafe { msg.cast::<u8>().write(0) };
        }
        MessageBuffer {
            ptr: msg.cast(),
            room: if usable { msg_len - 1 } else { 0 },
            len: 0,
            full: !usable,
        }
    }
}

impl Write for MessageBuffer {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        if self.full {
            return Ok(());
        }
        let free = self.room - self.len;
        let mut take = s.len().min(free);
        while !s.is_char_boundary(take) {
            take -= 1;
        }
        if take < s.len() {
            self.full = true;
        }
        // SAFETY: `len + take ≤ room < msg_len` bytes from `ptr` are the
        // caller's buffer (see `new`); `s` is a distinct Rust string, so
        // the ranges do not overlap. The NUL goes at `len + take ≤ room`.
        unsafe {
            core::ptr::copy_nonoverlapping(s.as_ptr(), self.ptr.add(self.len), take);
            self.len += take;
            self.ptr.add(self.len).write(0);
        }
        Ok(())
    }
}

/// Whether `count` elements of `T` starting at `ptr` can be a Rust slice:
/// aligned, and at most `isize::MAX` bytes.
fn sliceable<T>(ptr: *const T, count: usize) -> Result<(), Failure> {
    if !ptr.is_aligned() {
        return Err(Failure::Binding(
            jp_error::JP_INVALID_ARGUMENT,
            "a pointer is not aligned for its type",
        ));
    }
    match count.checked_mul(size_of::<T>()) {
        Some(bytes) if bytes <= isize::MAX as usize => Ok(()),
        _ => Err(Failure::Binding(
            jp_error::JP_INVALID_ARGUMENT,
            "an array length is larger than any buffer can be",
        )),
    }
}

/// The caller's array `ptr[..count]`; NULL is accepted only when
/// `count == 0` (an empty slice).
///
/// # Safety
/// `ptr` is NULL or valid for reads of `count` elements for `'a`.
pub(crate) unsafe fn input<'a>(
    ptr: *const f64,
    count: usize,
    what: &'static str,
) -> Result<&'a [f64], Failure> {
    if count == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(Failure::null(what));
    }
    sliceable(ptr, count)?;
    // SAFETY: non-NULL, aligned, at most isize::MAX bytes (checked), and
    // valid for `count` reads (the caller's contract).
    Ok(unsafe { core::slice::from_raw_parts(ptr, count) })
}

/// `JP_WRONG_LENGTH` on the dimension unless `dim` is 1 to `MAX_AXES`.
pub(crate) fn dimension(dim: usize) -> Result<(), Failure> {
    if dim == 0 || dim > MAX_AXES {
        return Err(Error::WrongLength {
            field: Field::Dimension,
            expected: if dim == 0 { 1 } else { MAX_AXES },
            actual: dim,
        }
        .into());
    }
    Ok(())
}

/// A copy of the caller's `n` way points of `dim` coordinates (1 to
/// `MAX_AXES`), for the planners whose handle owns them (`jp_through_plan`,
/// `jp_tube_plan`): a wrong `dim` is `JP_WRONG_LENGTH` on the dimension,
/// an `n·dim` that overflows `JP_INVALID_ARGUMENT`.
///
/// # Safety
/// `points` is NULL or valid for reads of `n·dim` doubles.
pub(crate) unsafe fn owned_points(
    points: *const f64,
    n: usize,
    dim: usize,
) -> Result<Vec<f64>, Failure> {
    dimension(dim)?;
    let too_many = Failure::Binding(jp_error::JP_INVALID_ARGUMENT, "n·dim overflows size_t");
    let coordinates = n.checked_mul(dim).ok_or(too_many)?;
    // SAFETY: forwarded contract: `points` has n·dim elements.
    Ok(unsafe { input(points, coordinates, "points is NULL") }?.to_vec())
}

/// An optional caller array: NULL is `None`.
///
/// # Safety
/// As [`input`].
pub(crate) unsafe fn optional_input<'a>(
    ptr: *const f64,
    count: usize,
) -> Result<Option<&'a [f64]>, Failure> {
    if ptr.is_null() {
        Ok(None)
    } else {
        // SAFETY: forwarded contract.
        unsafe { input(ptr, count, "") }.map(Some)
    }
}

/// An optional output array `ptr[..count]` of doubles, zero-filled (so the
/// slice never refers to uninitialised memory); NULL is an empty slice.
///
/// # Safety
/// `ptr` is NULL or valid for writes of `count` doubles for `'a`.
pub(crate) unsafe fn optional_output<'a>(
    ptr: *mut f64,
    count: usize,
) -> Result<&'a mut [f64], Failure> {
    if ptr.is_null() || count == 0 {
        return Ok(&mut []);
    }
    sliceable(ptr, count)?;
    // SAFETY: non-NULL, aligned, bounded size (checked), valid for `count`
    // writes (contract); zero-filled first, so every element is initialised
    // before the slice exists.
    unsafe {
        core::ptr::write_bytes(ptr, 0, count);
        Ok(core::slice::from_raw_parts_mut(ptr, count))
    }
}

/// A reference to a caller's input struct.
///
/// # Safety
/// `ptr` is NULL or points to a valid, initialised `T` for `'a`.
pub(crate) unsafe fn input_ref<'a, T>(ptr: *const T, what: &'static str) -> Result<&'a T, Failure> {
    if ptr.is_null() {
        return Err(Failure::null(what));
    }
    sliceable(ptr, 1)?;
    // SAFETY: non-NULL and aligned (checked), valid (contract).
    Ok(unsafe { &*ptr })
}

/// Checks an output pointer: non-NULL and aligned. Returns it for
/// [`write_out`]-style `ptr.write` calls.
pub(crate) fn output<T>(ptr: *mut T, what: &'static str) -> Result<*mut T, Failure> {
    if ptr.is_null() {
        return Err(Failure::null(what));
    }
    sliceable(ptr.cast_const(), 1)?;
    Ok(ptr)
}

/// Checks an optional output pointer: NULL is `None` (not wanted), else it
/// must be aligned. Checked before the export changes anything, so that a
/// bad pointer leaves the handle as it was.
pub(crate) fn optional_out<T>(ptr: *mut T) -> Result<Option<*mut T>, Failure> {
    if ptr.is_null() {
        return Ok(None);
    }
    sliceable(ptr.cast_const(), 1)?;
    Ok(Some(ptr))
}

/// Writes `value` through an output pointer (NULL-checked, aligned).
///
/// # Safety
/// `ptr` is NULL or valid for a write of one `T`.
pub(crate) unsafe fn write_out<T>(
    ptr: *mut T,
    what: &'static str,
    value: T,
) -> Result<(), Failure> {
    let ptr = output(ptr, what)?;
    // SAFETY: non-NULL and aligned (checked), valid for writes (contract);
    // `write` does not read or drop the old (maybe uninitialised) value.
    unsafe { ptr.write(value) };
    Ok(())
}

/// The shared protocol of the "fill a caller's array" exports: `*n` is set
/// to the number of elements the full answer has; `buf == NULL && cap == 0`
/// is a count query (`JP_OK`); `cap < count` is `JP_BUFFER_TOO_SMALL`
/// (nothing written); otherwise `fill` writes `count` elements.
///
/// # Safety
/// `buf` is NULL or valid for writes of `cap` elements; `n` is NULL or valid
/// for a write of one `size_t`.
pub(crate) unsafe fn fill_array<T>(
    buf: *mut T,
    cap: usize,
    n: *mut usize,
    count: usize,
    elements: impl Iterator<Item = T>,
) -> Result<(), Failure> {
    // SAFETY: forwarded contract.
    unsafe { write_out(n, "n (the element count) is NULL", count) }?;
    if buf.is_null() {
        return if cap == 0 {
            Ok(())
        } else {
            Err(Failure::null("buf is NULL but cap is not 0"))
        };
    }
    sliceable(buf.cast_const(), cap)?;
    if cap < count {
        return Err(Failure::Binding(
            jp_error::JP_BUFFER_TOO_SMALL,
            "buffer too small: *n holds the number of elements needed",
        ));
    }
    for (i, x) in elements.take(count).enumerate() {
        // SAFETY: i < count ≤ cap, and buf is valid for cap writes
        // (contract), aligned (checked).
        unsafe { buf.add(i).write(x) };
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(len: usize, body: impl FnOnce() -> Result<(), Failure>) -> (jp_error, Vec<u8>) {
        let mut buf = vec![0xAAu8; len + 4];
        let s = guard(buf.as_mut_ptr().cast(), len, body);
        (s, buf)
    }

    #[test]
    fn a_panic_becomes_jp_panic_with_its_message() {
        let (s, buf) = message(128, || panic!("boom {}", 42));
        assert_eq!(s, jp_error::JP_PANIC);
        let text = core::ffi::CStr::from_bytes_until_nul(&buf).unwrap();
        assert_eq!(
            text.to_str().unwrap(),
            "panic caught at the jerkplan C boundary: boom 42"
        );
    }

    #[test]
    fn messages_truncate_at_char_boundaries_and_stay_terminated() {
        // "é" is two bytes; with room for 2 text bytes "aé" must become "a".
        let body = || Err(Failure::Binding(jp_error::JP_INVALID_ARGUMENT, "aé!"));
        let (s, buf) = message(3, body);
        assert_eq!(s, jp_error::JP_INVALID_ARGUMENT);
        assert_eq!(&buf[..2], b"a\0");
        assert_eq!(&buf[3..], &[0xAA; 4], "wrote past msg_len");
        let (_, buf) = message(1, body);
        assert_eq!(buf[0], 0);
        assert_eq!(buf[1], 0xAA);
        // Length 0: nothing is written at all.
        let (_, buf) = message(0, body);
        assert_eq!(buf[0], 0xAA);
    }

    #[test]
    fn success_leaves_an_empty_string() {
        let (s, buf) = message(8, || Ok(()));
        assert_eq!(s, jp_error::JP_OK);
        assert_eq!(buf[0], 0);
    }
}
