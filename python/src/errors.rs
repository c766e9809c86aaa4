//! The Python exceptions and how each Rust error maps onto them.
//!
//! Every exception derives from `faultline.FaultlineError`; bad arguments also derive from
//! `ValueError` and non-finite results from `ArithmeticError`, so generic handlers work too.
//! The message is the Rust error's one-line text (it names the file, link or joint).

use faultline_composite::InputError;
use faultline_failures::FailuresError;
use faultline_kinematics::KinematicsError;
use faultline_maps::MapError as MapsError;
use faultline_measures::MeasuresError;
use faultline_moments::MomentsError;
use faultline_redundancy::RedundancyError;
use pyo3::exceptions::{PyArithmeticError, PyException, PyValueError};
use pyo3::prelude::*;
use pyo3::{create_exception, PyErr};

create_exception!(faultline, FaultlineError, PyException, "Every error faultline raises derives from this.");
create_exception!(
    faultline,
    RobotFileError,
    FaultlineError,
    "A robot file (URDF or D-H TOML) that cannot be read, parsed or made into a chain."
);
create_exception!(
    faultline,
    MeshError,
    FaultlineError,
    "A link's geometry (mesh file, primitive, inertial) that gives no valid moments."
);
create_exception!(
    faultline,
    UnreachableError,
    FaultlineError,
    "No configuration inside the joint limits reaches the asked tool pose."
);
create_exception!(
    faultline,
    SingularError,
    FaultlineError,
    "A singular Jacobian or a self-motion that cannot be traced through a singularity."
);
create_exception!(
    faultline,
    MapError,
    FaultlineError,
    "A workspace map request (grid, shard, map file) that cannot be carried out."
);

/// `InvalidInputError(FaultlineError, ValueError)`: a bad argument (q, spec, option).
pub struct InvalidInputError;
/// `NumericalError(FaultlineError, ArithmeticError)`: a result that is not finite.
pub struct NumericalError;

/// The exception classes with two bases, created once per interpreter.
static INVALID_INPUT: pyo3::sync::PyOnceLock<Py<pyo3::types::PyType>> = pyo3::sync::PyOnceLock::new();
static NUMERICAL: pyo3::sync::PyOnceLock<Py<pyo3::types::PyType>> = pyo3::sync::PyOnceLock::new();

/// A new exception class `faultline.NAME` deriving from `FaultlineError` and `extra`.
fn two_base_class(
    py: Python<'_>,
    name: &str,
    extra: &Bound<'_, pyo3::types::PyType>,
    doc: &str,
) -> PyResult<Py<pyo3::types::PyType>> {
    let bases = pyo3::types::PyTuple::new(
        py,
        [py.get_type::<FaultlineError>().into_any(), extra.clone().into_any()],
    )?;
    let dict = pyo3::types::PyDict::new(py);
    dict.set_item("__doc__", doc)?;
    dict.set_item("__module__", "faultline")?;
    let class = py.get_type::<pyo3::types::PyType>().call1((name, bases, dict))?;
    Ok(class.cast_into::<pyo3::types::PyType>()?.unbind())
}

/// `faultline.InvalidInputError`.
pub fn invalid_input_type(py: Python<'_>) -> PyResult<&Bound<'_, pyo3::types::PyType>> {
    INVALID_INPUT
        .get_or_try_init(py, || {
            two_base_class(
                py,
                "InvalidInputError",
                &py.get_type::<PyValueError>(),
                "A bad argument: q, a failure spec, an option.",
            )
        })
        .map(|t| t.bind(py))
}

/// `faultline.NumericalError`.
pub fn numerical_type(py: Python<'_>) -> PyResult<&Bound<'_, pyo3::types::PyType>> {
    NUMERICAL
        .get_or_try_init(py, || {
            two_base_class(
                py,
                "NumericalError",
                &py.get_type::<PyArithmeticError>(),
                "A result that is NaN or infinite.",
            )
        })
        .map(|t| t.bind(py))
}

/// Which Python class an error belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// `FaultlineError` itself.
    Base,
    /// `RobotFileError`.
    RobotFile,
    /// `MeshError`.
    Mesh,
    /// `InvalidInputError`.
    InvalidInput,
    /// `UnreachableError`.
    Unreachable,
    /// `SingularError`.
    Singular,
    /// `NumericalError`.
    Numerical,
    /// `MapError`.
    Map,
}

/// The class of a kinematics error.
pub fn of_kinematics(e: &KinematicsError) -> Class {
    use KinematicsError as K;
    match e {
        K::WrongLength { .. }
        | K::NonFinite { .. }
        | K::ValueTooLarge { .. }
        | K::UnknownConfiguration { .. }
        | K::BadConfiguration { .. }
        | K::LinkOutOfRange { .. }
        | K::InvalidIkRequest { .. } => Class::InvalidInput,
        K::Unreachable { .. } => Class::Unreachable,
        _ => Class::RobotFile,
    }
}

/// The class of a composite input error (bad arrays handed to a measure).
pub fn of_input(_: &InputError) -> Class {
    Class::InvalidInput
}

/// The class of a moments error.
pub fn of_moments(e: &MomentsError) -> Class {
    match e {
        MomentsError::UnknownWeighting { .. } | MomentsError::UnknownMeshPolicy { .. } => Class::InvalidInput,
        _ => Class::Mesh,
    }
}

/// The class of a failures error.
pub fn of_failures(e: &FailuresError) -> Class {
    use FailuresError as F;
    match e {
        F::Kinematics(k) => of_kinematics(k),
        F::Moments(m) => of_moments(m),
        F::NonFiniteResult { .. } => Class::Numerical,
        F::BadGravity { .. } | F::BadMoments { .. } => Class::RobotFile,
        _ => Class::InvalidInput,
    }
}

/// The class of a measures error.
pub fn of_measures(e: &MeasuresError) -> Class {
    match e {
        MeasuresError::NonFiniteResult { .. } => Class::Numerical,
        _ => Class::InvalidInput,
    }
}

/// The class of a redundancy error.
pub fn of_redundancy(e: &RedundancyError) -> Class {
    use RedundancyError as R;
    match e {
        R::Unreachable { .. } => Class::Unreachable,
        R::Singular { .. } | R::TraceFailed { .. } => Class::Singular,
        R::NonFinite { .. } | R::NonFiniteCriterion { .. } => Class::Numerical,
        R::Failures(f) => of_failures(f),
        R::Measures(m) => of_measures(m),
        R::Kinematics(k) => of_kinematics(k),
        _ => Class::InvalidInput,
    }
}

/// The class of a maps error (a redundancy error inside keeps its own class).
pub fn of_maps(e: &MapsError) -> Class {
    match e {
        MapsError::Redundancy(r) => of_redundancy(r),
        _ => Class::Map,
    }
}

/// The class of an application-layer error: a layer's error keeps its class, a bad value
/// given to the layer is invalid input.
pub fn of_facade(e: &faultline::Error) -> Class {
    use faultline::Error as E;
    match e {
        E::Kinematics(k) => of_kinematics(k),
        E::Moments(m) => of_moments(m),
        E::Input(i) => of_input(i),
        E::Failures(f) => of_failures(f),
        E::Measures(m) => of_measures(m),
        E::Redundancy(r) => of_redundancy(r),
        E::Maps(m) => of_maps(m),
        E::Clearance(c) => of_clearance(c),
        _ => Class::InvalidInput,
    }
}

/// The class of a clearance error: a mesh that does not load is a mesh error, the rest
/// (a bad scene, inputs out of step) invalid input.
pub fn of_clearance(e: &faultline::clearance::ClearanceError) -> Class {
    use faultline::clearance::ClearanceError as C;
    match e {
        C::LinkMesh { .. } | C::ObstacleMesh { .. } | C::EmptyLinkMesh { .. } => Class::Mesh,
        _ => Class::InvalidInput,
    }
}

/// The Python exception of `class` with `message`.
pub fn raise(class: Class, message: String) -> PyErr {
    Python::attach(|py| {
        let class_type = match class {
            Class::Base => Ok(py.get_type::<FaultlineError>()),
            Class::RobotFile => Ok(py.get_type::<RobotFileError>()),
            Class::Mesh => Ok(py.get_type::<MeshError>()),
            Class::Unreachable => Ok(py.get_type::<UnreachableError>()),
            Class::Singular => Ok(py.get_type::<SingularError>()),
            Class::Map => Ok(py.get_type::<MapError>()),
            Class::InvalidInput => invalid_input_type(py).cloned(),
            Class::Numerical => numerical_type(py).cloned(),
        };
        match class_type {
            Ok(t) => PyErr::from_type(t, message),
            Err(e) => e,
        }
    })
}

/// A Rust error on its way to Python: its class and message.
#[derive(Debug)]
pub struct Error {
    /// The Python class.
    pub class: Class,
    /// The one-line message.
    pub message: String,
}

impl Error {
    /// An `InvalidInputError` with `message`.
    pub fn invalid(message: impl Into<String>) -> Self {
        Error { class: Class::InvalidInput, message: message.into() }
    }
}

impl From<Error> for PyErr {
    fn from(e: Error) -> PyErr {
        raise(e.class, e.message)
    }
}

macro_rules! from_error {
    ($($t:ty => $f:ident),* $(,)?) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Self {
                Error { class: $f(&e), message: e.to_string() }
            }
        }
    )*};
}

from_error! {
    KinematicsError => of_kinematics,
    InputError => of_input,
    MomentsError => of_moments,
    FailuresError => of_failures,
    MeasuresError => of_measures,
    RedundancyError => of_redundancy,
    MapsError => of_maps,
    faultline::Error => of_facade,
}

/// The result type of the Rust side of a binding (converted to a Python exception at the edge).
pub type Result<T> = std::result::Result<T, Error>;

/// Adds the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("FaultlineError", py.get_type::<FaultlineError>())?;
    m.add("RobotFileError", py.get_type::<RobotFileError>())?;
    m.add("MeshError", py.get_type::<MeshError>())?;
    m.add("UnreachableError", py.get_type::<UnreachableError>())?;
    m.add("SingularError", py.get_type::<SingularError>())?;
    m.add("MapError", py.get_type::<MapError>())?;
    m.add("InvalidInputError", invalid_input_type(py)?)?;
    m.add("NumericalError", numerical_type(py)?)?;
    Ok(())
}
