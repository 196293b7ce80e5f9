//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test file uses a different part

/// The scripted model endpoint lives with the model client's own tests.
#[path = "../../../formalize/tests/support/mock_model.rs"]
pub mod mock_model;

/// The reviewable summary of a large task spec, shared with the core's golden tests.
#[path = "../../../lang/tests/support/summary.rs"]
pub mod summary;
