//! Headless tests of the plugin under `MinimalPlugins` (one test binary: Bevy links once).

mod assets;
mod clock;
mod commands;
mod common;
#[cfg(feature = "render")]
mod debug;
mod diagnostics;
mod drag;
mod interpolation;
mod joints;
mod loader;
mod matches_core;
mod nan_guard;
mod placement;
mod reflect;
mod scene;
mod world;
