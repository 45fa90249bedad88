//! `TriangleMesh::from_stl` (ASCII and binary) on arbitrary bytes: no panic, and an Ok mesh is
//! finite.
#![no_main]
use libfuzzer_sys::fuzz_target;
use sail_core::TriangleMesh;
use sail_core_fuzz::{check_mesh, scratch_file};

fuzz_target!(|data: &[u8]| {
    let path = scratch_file("stl", data);
    if let Ok(mesh) = TriangleMesh::from_stl(&path) {
        check_mesh(&mesh);
    }
});
