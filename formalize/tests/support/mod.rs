//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test file uses a different part

pub mod mock_model;
