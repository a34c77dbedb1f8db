//! The criterion benchmarks live in `benches/` (`cargo bench -p benches`); this library
//! is empty. `examples/qp_profile.rs` runs the same problems for instruction counting under
//! callgrind.
