//! Why a figure could not be drawn: plotters' drawing errors and the PNG
//! encoder's, as one type the painters return with `?`.

use plotters::drawing::DrawingAreaErrorKind;

/// A drawing that failed, in words.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct DrawError(pub String);

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for DrawError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        DrawError(format!("drawing failed: {e:?}"))
    }
}

impl From<png::EncodingError> for DrawError {
    fn from(e: png::EncodingError) -> Self {
        DrawError(format!("cannot encode the PNG: {e}"))
    }
}

/// What a painter returns.
pub type Painted<T = ()> = Result<T, DrawError>;

/// For a shell that reports errors as text (the explorer's status line).
impl From<DrawError> for String {
    fn from(e: DrawError) -> String {
        e.0
    }
}
