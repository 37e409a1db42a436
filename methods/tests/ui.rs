//! The DSL's compile errors, each at the user's tokens with what to write instead
//! (`tests/ui/*.rs` and their `.stderr`, at the workspace root), and the forms it accepts
//! (`tests/pass`). The cases build against sph-runtime without its GPU backend, which
//! keeps their one-off build short. After an intended change of a message:
//! `TRYBUILD=overwrite cargo test -p sph-methods --test ui`, and review the diff.

#[test]
fn compile_errors_teach() {
    let t = trybuild::TestCases::new();
    t.compile_fail("../tests/ui/*.rs");
    t.pass("../tests/pass/*.rs");
}
