//! Scene files: TOML in, a validated [`Scene`] out.
//!
//! Two layers, as a command-line tool turns raw flags into checked arguments:
//! [`raw`] is what serde reads (every field optional, unknown keys kept), and
//! validation (`validate.rs`) turns it into a [`Network`] or a list of every problem found.

mod error;
pub mod raw;
mod seed;
mod validate;

pub use error::SceneError;
pub use seed::{SEED_EXAMPLE_1, SEED_EXAMPLE_1_ORIGIN};

use num_rational::BigRational;

use crate::engine::{SolveError, SolveOptions, solve};
use crate::network::Network;
use crate::number::Number;
use crate::results::Solution;

/// A validated scene: a name, an optional horizon and the rod network.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The scene's name: its `name`, else the file's name.
    pub name: String,
    /// The horizon written in the file, if any (`--until` overrides it).
    pub until: Option<BigRational>,
    /// The validated rod network.
    pub network: Network,
}

impl Scene {
    /// Parses and validates a scene from TOML text; `origin` names the text
    /// in error messages.
    ///
    /// ```
    /// use exactwave::scene::Scene;
    /// let err = Scene::from_toml_str(r#"
    ///     [[segment]]
    ///     name = "rod2"
    ///     length = "-0.2"
    ///     area = "1"
    /// "#, "inline").unwrap_err();
    /// let text = err.to_string();
    /// assert!(text.contains(r#"segment "rod2": length must be > 0, got -1/5"#));
    /// assert!(text.contains(r#"segment "rod2": left end is attached to no node"#));
    /// ```
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Scene, SceneError> {
        let raw: raw::RawScene = toml::from_str(text).map_err(|e| SceneError::Syntax {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        validate::validate(raw).map_err(|problems| SceneError::Invalid {
            origin: origin.to_string(),
            problems,
        })
    }

    /// Solves the scene with the number type `T`: the library's entry point.
    ///
    /// ```
    /// use exactwave::engine::SolveOptions;
    /// use exactwave::number::SmallRational;
    /// use exactwave::scene::Scene;
    ///
    /// let scene = Scene::seed_example_1();
    /// let options = SolveOptions::until(scene.until.clone().unwrap());
    /// let solution = scene.solve::<SmallRational>(&options).unwrap();
    /// // Impact, separation, second collision and the barrier's two events.
    /// assert_eq!(solution.transitions.len(), 8);
    /// ```
    pub fn solve<T: Number>(&self, options: &SolveOptions) -> Result<Solution<T>, SolveError<T>> {
        solve::<T>(&self.network, &self.name, options)
    }

    /// The seed paper's Example 1 (embedded).
    pub fn seed_example_1() -> Scene {
        Self::from_toml_str(SEED_EXAMPLE_1, SEED_EXAMPLE_1_ORIGIN)
            .expect("the embedded seed scene is valid")
    }

    /// Reads, parses and validates a scene file. A scene without a `name`
    /// is named after its file (`tests/bar.toml` → `bar`).
    pub fn from_file(path: impl AsRef<std::path::Path>) -> Result<Scene, SceneError> {
        let (text, origin, stem) = read_scene_file(path.as_ref())?;
        let mut scene = Self::from_toml_str(&text, &origin)?;
        if scene.name.is_empty() {
            scene.name = stem;
        }
        Ok(scene)
    }
}

/// A scene (or template) file's text, its path as the origin of messages,
/// and its stem (the name of a scene that gives none).
pub(crate) fn read_scene_file(
    path: &std::path::Path,
) -> Result<(String, String, String), SceneError> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| SceneError::Read {
        origin: origin.clone(),
        source,
    })?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    Ok((text, origin, stem))
}
