//! Why a scene could not be loaded.

use crate::network::Problems;

/// A scene that could not be read, parsed or validated. `origin` is the file
/// path (or a label such as `<embedded seed example 1>`).
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("cannot read scene file {origin}")]
    Read {
        origin: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{origin}: not a valid TOML scene: {message}")]
    Syntax { origin: String, message: String },
    #[error("{origin}: {} problem{}:\n{problems}", .problems.0.len(), if .problems.0.len() == 1 { "" } else { "s" })]
    Invalid { origin: String, problems: Problems },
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
