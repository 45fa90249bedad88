//! The one error type of the crate.

use thiserror::Error;

/// Every failure `sail-core` reports. Bad input is never a panic and never a silent NaN.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SailError {
    /// An argument is outside its accepted range; `name` is the argument (or field) and
    /// `expected` says what is accepted.
    #[error("invalid `{name}`: expected {expected}, got {got}")]
    InvalidArgument {
        /// Name of the argument or field, as the caller spells it.
        name: String,
        /// The accepted range or form.
        expected: String,
        /// What was passed, formatted.
        got: String,
    },
    /// The tensor model does not equal the physical force for this Sun direction: some
    /// facet is lit from behind (the model assumes every facet faces the Sun).
    #[error(
        "tensor model not valid for r_hat = {r_hat:?}: {back_lit} facet(s) or normal sample(s) are \
         back-lit (n·r̂ > 0); use the facet-sum fallback or another attitude"
    )]
    NotLit {
        /// The Sun direction that was asked for.
        r_hat: [f64; 3],
        /// How many facets (or normal samples, for closed forms) are lit from behind.
        back_lit: usize,
    },
    /// An exact facet-by-facet sum was requested but a part of the sail keeps no facets.
    #[error(
        "validity = facet_sum needs facets, but part {part} keeps none (closed-form tensors); build \
         it from a mesh or use another validity"
    )]
    NoFacets {
        /// Index of the sail part without facets.
        part: usize,
    },
    /// A mesh file could not be read.
    #[error("cannot read mesh `{path}`: {reason}")]
    MeshFile {
        /// The file.
        path: String,
        /// What went wrong.
        reason: String,
    },
    /// A numerical routine failed (should not happen for finite input).
    #[error("numerical failure in {what}")]
    Numerical {
        /// Which routine failed.
        what: String,
    },
    /// An error from inside a longer computation (a propagation step, a search), with where
    /// it happened; [`SailError::root`] gives the underlying error.
    #[error("{context}: {source}")]
    During {
        /// Where, e.g. `at t = 1.2e5 s, in force model "sail"`.
        context: String,
        /// The underlying error.
        source: Box<SailError>,
    },
}

impl SailError {
    /// The same error with the argument name of an [`SailError::InvalidArgument`] passed through
    /// `rename` (other variants unchanged): for naming a batch row (`r_hat[3]`) or the caller's
    /// spelling of an argument.
    pub fn renamed(self, rename: impl FnOnce(String) -> String) -> SailError {
        match self {
            SailError::InvalidArgument {
                name,
                expected,
                got,
            } => SailError::InvalidArgument {
                name: rename(name),
                expected,
                got,
            },
            other => other,
        }
    }

    /// The underlying error, through any [`SailError::During`] layers.
    pub fn root(&self) -> &SailError {
        match self {
            SailError::During { source, .. } => source.root(),
            other => other,
        }
    }
}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, SailError>;

impl SailError {
    /// Shorthand for [`SailError::InvalidArgument`].
    pub fn invalid(
        name: impl Into<String>,
        expected: impl Into<String>,
        got: impl std::fmt::Debug,
    ) -> Self {
        SailError::InvalidArgument {
            name: name.into(),
            expected: expected.into(),
            got: format!("{got:?}"),
        }
    }
}
