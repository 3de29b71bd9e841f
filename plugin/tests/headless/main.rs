//! Headless tests of the plugin under `MinimalPlugins` (one test binary: Bevy links once).

mod assets;
mod commands;
mod common;
mod matches_core;
mod nan_guard;
mod world;
