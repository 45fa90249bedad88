//! What the fuzz targets check of every value a reader returns: no panic on the way (libFuzzer
//! reports one as a crash) and only finite numbers in an Ok result.

use sail_core::{Mat3, Sail, SailTensors, TriangleMesh, Validity, Vec3, AU_M};
use std::path::PathBuf;

fn finite_vec(what: &str, v: &Vec3) {
    assert!(v.iter().all(|x| x.is_finite()), "{what} not finite: {v:?}");
}

fn finite_mat(what: &str, m: &Mat3) {
    assert!(m.iter().all(|x| x.is_finite()), "{what} not finite: {m:?}");
}

fn finite_tensor3(what: &str, t: &sail_core::Tensor3) {
    assert!(
        t.data.iter().flatten().flatten().all(|x| x.is_finite()),
        "{what} not finite: {t:?}"
    );
}

/// Every tensor and the reference point are finite.
pub fn check_tensors(t: &SailTensors) {
    finite_vec("J1", &t.j1);
    finite_mat("J2", &t.j2);
    finite_tensor3("J3", &t.j3);
    finite_mat("K2", &t.k2);
    finite_tensor3("K3", &t.k3);
    finite_mat("L", &t.l);
    finite_vec("reference point", &t.reference_point);
    assert!(t.area_m2().is_finite(), "area not finite");
}

/// Sun-to-sail directions the force and moment of a read sail are evaluated at.
const DIRECTIONS: [[f64; 3]; 4] = [
    [0.0, 0.0, -1.0],
    [0.3, -0.2, -0.9],
    [-0.7, 0.1, -0.7],
    [0.0, 0.0, 1.0],
];

/// Force and moment of every Ok evaluation are finite (the policies may refuse a direction).
pub fn check_evaluations(sail: &Sail) {
    for d in DIRECTIONS {
        let r = Vec3::new(d[0], d[1], d[2]);
        for validity in [Validity::Unchecked, Validity::Error, Validity::FacetSum] {
            if let Ok(fm) = sail.evaluate(&r, AU_M, validity) {
                finite_vec("force", &fm.force);
                finite_vec("moment", &fm.moment);
            }
        }
    }
}

/// The vertices are finite, and so are the tensors when they can be made.
pub fn check_mesh(m: &TriangleMesh) {
    for v in m.vertices() {
        finite_vec("vertex", v);
    }
    assert!(!m.triangles().is_empty(), "a mesh without triangles");
    if let Ok(t) = m.tensors() {
        check_tensors(&t);
    }
}

/// A file of this process for the readers, which take a path: `extension` names the format.
pub fn scratch_file(extension: &str, data: &[u8]) -> PathBuf {
    let path =
        std::env::temp_dir().join(format!("sail-core-fuzz-{}.{extension}", std::process::id()));
    std::fs::write(&path, data).expect("the scratch file can be written");
    path
}
