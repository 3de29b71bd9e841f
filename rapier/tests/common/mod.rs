//! Helpers shared by the contact tests.

use lagrange_cad::Description;

/// The URDF text `urdf` written as `name.urdf` in a fresh temporary folder and loaded.
pub fn load_urdf(name: &str, urdf: &str) -> Description {
    let dir = std::env::temp_dir().join(format!("lagrange_contact_{name}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp folder");
    let path = dir.join(format!("{name}.urdf"));
    std::fs::write(&path, urdf).expect("urdf");
    lagrange_cad::load(&path, &Default::default()).expect("loads")
}
