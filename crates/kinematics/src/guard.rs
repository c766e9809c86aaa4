//! Running a dependency's parser that may panic on malformed input (urdf-rs and its XML
//! reader here, mesh-loader and parry in the moments crate): the panic is caught and
//! becomes the caller's typed error, and its message (with the build machine's source
//! paths) does not reach the user. Once, the first time it is needed, the process's panic
//! hook is wrapped: the wrapper stays silent while this thread is inside [`quietly`] and
//! passes every other panic to the hook that was installed before.

use std::cell::Cell;
use std::panic::{catch_unwind, UnwindSafe};
use std::sync::Once;

thread_local! {
    static QUIET: Cell<bool> = const { Cell::new(false) };
}

static HOOK: Once = Once::new();

/// Runs `f`, catching a panic (returned as `Err`) without printing it.
///
/// ```
/// use faultline_kinematics::guard::quietly;
/// assert!(quietly(|| -> u8 { panic!("inside a parser") }).is_err());
/// assert_eq!(quietly(|| 7).ok(), Some(7));
/// ```
pub fn quietly<T>(f: impl FnOnce() -> T + UnwindSafe) -> std::thread::Result<T> {
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !QUIET.with(Cell::get) {
                previous(info);
            }
        }));
    });
    let was = QUIET.with(|q| q.replace(true));
    let out = catch_unwind(f);
    QUIET.with(|q| q.set(was));
    out
}

#[cfg(test)]
mod tests {
    use super::quietly;

    #[test]
    fn a_caught_panic_is_an_err_and_a_value_passes_through() {
        assert!(quietly(|| -> u8 { panic!("inside a parser") }).is_err());
        assert_eq!(quietly(|| 7).ok(), Some(7));
    }
}
