//! Where the CAD samples are: one helper for the whole workspace
//! ([`lagrange_test_support`]), which honours `$LAGRANGE_CAD_SAMPLES` and says loudly
//! what it skips.

#![allow(unused_imports)] // each test binary uses part of this

pub use lagrange_test_support::{kept, kept_samples, sample, sample_collection, sample_files, sample_name};
