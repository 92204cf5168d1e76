pub mod engine;
pub mod network;
pub mod number;
pub mod results;
pub mod scene;
