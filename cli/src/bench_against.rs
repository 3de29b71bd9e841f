//! `lagrange bench --against LIB`: another implementation's timings in the same process,
//! its batches alternating with ours, so that both sample the same moments of the machine.
//!
//! `LIB` is a shared library with this C interface (`tests/benches/pinocchio_bench.cpp`
//! implements it for Pinocchio):
//!
//! ```c
//! const char *lagrange_bench_name(void);                 // e.g. "Pinocchio 4.1.0"
//! void *lagrange_bench_open(const char *model, const char *frame, uint32_t states, uint64_t seed);
//! const char *lagrange_bench_error(void);                // why the last open failed
//! uint32_t lagrange_bench_nv(void *bench);
//! double lagrange_bench_batch_ns(void *bench, uint32_t algorithm, uint32_t rounds);
//! void lagrange_bench_close(void *bench);
//! ```
//!
//! `open` loads `model` (in the library's own format), finds `frame` and draws `states`
//! states from `seed`, or returns NULL. `batch_ns` makes `rounds` passes over the states
//! with one call of `algorithm` per state and returns ns per call; the algorithms are
//! numbered as [`ALGORITHMS`].

use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};

use libloading::Library;

/// The algorithms a library times, in the order of their numbers: ours as `lagrange bench`
/// reports them (the mass matrix full and symmetric), then the mass matrix's upper
/// triangle only.
pub const ALGORITHMS: [&str; 7] = ["rnea", "crba", "aba", "bias", "coriolis", "jacobian", "crba_upper"];

/// What went wrong with the library.
#[derive(Debug, thiserror::Error)]
pub enum AgainstError {
    /// The library did not load or lacks a function of the interface.
    #[error("cannot use `{}` as a bench library: {message}", library.display())]
    Library {
        /// The library's path.
        library: PathBuf,
        /// The loader's message.
        message: String,
    },
    /// The library could not open the model.
    #[error("{name} cannot open `{}`: {message}", model.display())]
    Open {
        /// The library's name for itself.
        name: String,
        /// The model given to it.
        model: PathBuf,
        /// The library's message.
        message: String,
    },
    /// The library's model has another number of velocity coordinates than ours.
    #[error("{name} reads `{}` with nv = {theirs}, Lagrange's model has nv = {ours}: not the same robot", model.display())]
    Mismatch {
        /// The library's name for itself.
        name: String,
        /// The model given to it.
        model: PathBuf,
        /// Its nv.
        theirs: u32,
        /// Ours.
        ours: usize,
    },
}

type OpenFn = unsafe extern "C" fn(*const c_char, *const c_char, u32, u64) -> *mut c_void;
type BatchFn = unsafe extern "C" fn(*mut c_void, u32, u32) -> f64;
type HandleFn<T> = unsafe extern "C" fn(*mut c_void) -> T;
type TextFn = unsafe extern "C" fn() -> *const c_char;

/// An opened bench library with its model and states; closed on drop.
pub struct Against {
    /// The library's name for itself.
    pub name: String,
    handle: *mut c_void,
    batch: BatchFn,
    close: HandleFn<()>,
    // Kept last: the function pointers above point into it.
    _library: Library,
}

impl Against {
    /// Loads `library`, opens `model` at `frame` with `states` states from `seed`, and
    /// checks that its nv is `nv`.
    pub fn open(
        library: &Path,
        model: &Path,
        frame: &str,
        states: u32,
        seed: u64,
        nv: usize,
    ) -> Result<Self, AgainstError> {
        let library_error =
            |e: libloading::Error| AgainstError::Library { library: library.to_owned(), message: e.to_string() };
        // SAFETY: loading runs the library's initialisers; the user named it to be run.
        let lib = unsafe { Library::new(library) }.map_err(library_error)?;
        // SAFETY: the symbols are the interface above, with these signatures.
        let (name, open, error, nv_of, batch, close) = unsafe {
            (
                *lib.get::<TextFn>(b"lagrange_bench_name\0").map_err(library_error)?,
                *lib.get::<OpenFn>(b"lagrange_bench_open\0").map_err(library_error)?,
                *lib.get::<TextFn>(b"lagrange_bench_error\0").map_err(library_error)?,
                *lib.get::<HandleFn<u32>>(b"lagrange_bench_nv\0").map_err(library_error)?,
                *lib.get::<BatchFn>(b"lagrange_bench_batch_ns\0").map_err(library_error)?,
                *lib.get::<HandleFn<()>>(b"lagrange_bench_close\0").map_err(library_error)?,
            )
        };
        // SAFETY: the interface returns NUL-terminated strings that live as long as the library.
        let text = |f: TextFn| unsafe { CStr::from_ptr(f()) }.to_string_lossy().into_owned();
        let name = text(name);
        let open_error = |message: String| AgainstError::Open { name: name.clone(), model: model.to_owned(), message };
        let c_model = CString::new(model.as_os_str().as_encoded_bytes()).map_err(|e| open_error(e.to_string()))?;
        let c_frame = CString::new(frame).map_err(|e| open_error(e.to_string()))?;
        // SAFETY: both strings are NUL-terminated and outlive the call.
        let handle = unsafe { open(c_model.as_ptr(), c_frame.as_ptr(), states, seed) };
        if handle.is_null() {
            return Err(open_error(text(error)));
        }
        let against = Against { name, handle, batch, close, _library: lib };
        // SAFETY: `handle` is the library's, open.
        let theirs = unsafe { nv_of(against.handle) };
        if theirs as usize != nv {
            return Err(AgainstError::Mismatch {
                name: against.name.clone(),
                model: model.to_owned(),
                theirs,
                ours: nv,
            });
        }
        Ok(against)
    }

    /// \[ns\] per call of algorithm `algorithm` (an index of [`ALGORITHMS`]) in one batch
    /// of `rounds` passes over the states.
    pub fn batch_ns(&mut self, algorithm: usize, rounds: u32) -> f64 {
        // SAFETY: `handle` is open; the algorithm numbers are the interface's.
        unsafe { (self.batch)(self.handle, algorithm as u32, rounds) }
    }
}

impl Drop for Against {
    fn drop(&mut self) {
        // SAFETY: `handle` is open and closed only here, before the library unloads.
        unsafe { (self.close)(self.handle) }
    }
}
