//! Why a scene could not be loaded.

use crate::network::Problems;

/// A scene that could not be read, parsed or validated. `origin` is the file
/// path (or a label such as `<embedded seed example 1>`).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SceneError {
    /// The file could not be read.
    #[error("cannot read scene file {origin}")]
    Read {
        /// The file path.
        origin: String,
        /// Why it could not be read.
        #[source]
        source: std::io::Error,
    },
    /// The text is not TOML of the scene's shape.
    #[error("{origin}: not a valid TOML scene: {message}")]
    Syntax {
        /// The file path or label.
        origin: String,
        /// The TOML parser's message, pointing at the line.
        message: String,
    },
    /// The scene was read but is not valid: every problem found.
    #[error("{origin}: {} problem{}:\n{problems}", .problems.0.len(), if .problems.0.len() == 1 { "" } else { "s" })]
    Invalid {
        /// The file path or label.
        origin: String,
        /// Each problem, naming its item and field.
        problems: Problems,
    },
}

impl SceneError {
    /// The file path or label the error is about.
    pub fn origin(&self) -> &str {
        match self {
            SceneError::Read { origin, .. }
            | SceneError::Syntax { origin, .. }
            | SceneError::Invalid { origin, .. } => origin,
        }
    }

    /// The individual problems of an invalid scene (empty for read and syntax
    /// errors).
    pub fn problems(&self) -> &[crate::network::Problem] {
        match self {
            SceneError::Invalid { problems, .. } => &problems.0,
            _ => &[],
        }
    }
}
