//! # lagrange_demos — Lagrange robots in Bevy windows
//!
//! Each demo is a binary (`cargo run -p lagrange_demos --bin NAME`; the default,
//! `gallery`, shows every built-in robot). This library is what they share:
//!
//! | module | what |
//! |---|---|
//! | [`args`] | the flags every demo takes: `--frames N`, `--screenshot FILE`, `--headless` |
//! | [`app`] | the window (or headless app) with stage, camera, panel and keyboard drive |
//! | [`harness`] | the scripted run: 1/60 s of simulated time per frame, PNG, exit |
//! | [`camera`] | the orbit camera (mouse) |
//! | [`panel`] | the on-screen panel: sim time, real-time factor, joints, torques, currents |
//! | [`drive`] | driving joints from the keyboard |
//! | [`scene`] | ground and lights |
//! | [`solo`] | the bundled Solo-12 with a floating base, crouched |
//! | [`autopilot`] | a demo's motion script (commands as functions of time) |
//! | [`bodies`] | meshes for the world's bodies |
//! | [`labels`] | names floating over robots |
//! | [`trail`] | the path of a robot's last link |

pub mod app;
pub mod args;
pub mod autopilot;
pub mod bodies;
pub mod camera;
pub mod drive;
pub mod harness;
pub mod labels;
pub mod panel;
pub mod scene;
pub mod solo;
pub mod trail;
