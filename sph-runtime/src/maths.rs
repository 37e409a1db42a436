//! The DSL's maths library, once: each function's name, argument and result kinds, and its
//! WGSL. The macros check calls against this table (`sph-macros` includes this file, which
//! therefore depends on nothing), the WGSL prelude is made from it (`wgsl::prelude`), and
//! the Rust function of an entry is `sph::dsl::<name>`. A test evaluates every entry on
//! both backends on the same inputs, singular matrices, zero and NaN included
//! (`gpu::maths_check`).
//!
//! Where WGSL's built-in differs from the Rust function on some input (WGSL's `min` of a
//! NaN, its `pow` of a negative base or of 0^0, its `determinant` rounding a singular
//! matrix to a tiny number), the entry has a prelude function of its own that computes what
//! the Rust one does.

/// The kind of a value in a formula.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MathsKind {
    Real,
    Vector,
    Matrix,
    /// An integer literal (`powi`'s exponent).
    Integer,
}

/// One function of the library.
#[derive(Clone, Copy, Debug)]
pub struct MathsFunction {
    /// As formulas call it, and as `sph::dsl` names its Rust function.
    pub name: &'static str,
    pub args: &'static [MathsKind],
    pub result: MathsKind,
    /// The name a WGSL call is spelt with: a built-in, or the prelude function below.
    pub wgsl: &'static str,
    /// The prelude's definition in 2D and in 3D ("": WGSL has it built in).
    pub wgsl_2d: &'static str,
    pub wgsl_3d: &'static str,
}

use MathsKind::{Integer as I, Matrix as M, Real as R, Vector as V};

/// An entry WGSL has built in.
const fn builtin(
    name: &'static str,
    args: &'static [MathsKind],
    result: MathsKind,
    wgsl: &'static str,
) -> MathsFunction {
    by_dimension(name, args, result, wgsl, "", "")
}

/// An entry with a prelude function, the same text in 2D and in 3D.
const fn prelude(
    name: &'static str,
    args: &'static [MathsKind],
    result: MathsKind,
    wgsl: &'static str,
    both: &'static str,
) -> MathsFunction {
    by_dimension(name, args, result, wgsl, both, both)
}

const fn by_dimension(
    name: &'static str,
    args: &'static [MathsKind],
    result: MathsKind,
    wgsl: &'static str,
    wgsl_2d: &'static str,
    wgsl_3d: &'static str,
) -> MathsFunction {
    MathsFunction {
        name,
        args,
        result,
        wgsl,
        wgsl_2d,
        wgsl_3d,
    }
}

/// The library. The Rust side's definitions are in `dsl.rs`; the prelude functions here
/// follow them step by step (the same comparisons, so the same answer for NaN).
pub const LIBRARY: &[MathsFunction] = &[
    builtin("dot", &[V, V], R, "dot"),
    builtin("norm", &[V], R, "length"),
    prelude(
        "norm2",
        &[V],
        R,
        "norm2",
        "fn norm2(v: VecN) -> Real { return dot(v, v); }\n",
    ),
    builtin("sqrt", &[R], R, "sqrt"),
    builtin("abs", &[R], R, "abs"),
    builtin("exp", &[R], R, "exp"),
    builtin("ln", &[R], R, "log"),
    builtin("sin", &[R], R, "sin"),
    builtin("cos", &[R], R, "cos"),
    builtin("tanh", &[R], R, "tanh"),
    // As `dsl::min`: b where b < a, else a (so min(NaN, 1) is NaN, min(1, NaN) is 1).
    prelude(
        "min",
        &[R, R],
        R,
        "dsl_min",
        "fn dsl_min(a: Real, b: Real) -> Real { return select(a, b, b < a); }\n",
    ),
    prelude(
        "max",
        &[R, R],
        R,
        "dsl_max",
        "fn dsl_max(a: Real, b: Real) -> Real { return select(a, b, b > a); }\n",
    ),
    prelude(
        "clamp",
        &[R, R, R],
        R,
        "dsl_clamp",
        "fn dsl_clamp(x: Real, lo: Real, hi: Real) -> Real { return dsl_min(dsl_max(x, lo), hi); }\n",
    ),
    // As C's pow, which Rust's powf is: x^0 = 1 and 1^y = 1 (NaN included), NaN else
    // where x or y is; 0 to a negative power is infinite; a negative base to an integer
    // power keeps the sign an odd one gives, to another power is NaN. WGSL's pow is
    // exp2(y log2(x)): NaN for any negative base and for 0^0, and lavapipe's gives 0 for
    // NaN^1 and 0^-1. (NaN is told by its bits, the prelude's `dsl_is_nan`.)
    prelude(
        "powf",
        &[R, R],
        R,
        "dsl_powf",
        "fn dsl_powf(x: Real, y: Real) -> Real {\n\
         \x20   if (y == 0.0 || x == 1.0) { return 1.0; }\n\
         \x20   if (dsl_is_nan(x) || dsl_is_nan(y)) { return x + y; }\n\
         \x20   let zero = x - x;\n\
         \x20   let odd = abs(y) < 16777216.0 && y == floor(y) && fract(0.5 * y) != 0.0;\n\
         \x20   if (x == 0.0) {\n\
         \x20       var r = 0.0;\n\
         \x20       if (y < 0.0) { r = 1.0 / abs(zero); }\n\
         \x20       if (odd && (bitcast<u32>(x) & 0x80000000u) != 0u) { r = -r; }\n\
         \x20       return r;\n\
         \x20   }\n\
         \x20   let r = pow(abs(x), y);\n\
         \x20   if (x < 0.0) {\n\
         \x20       if (y != floor(y)) { return zero / zero; }\n\
         \x20       if (odd) { return -r; }\n\
         \x20   }\n\
         \x20   return r;\n}\n",
    ),
    prelude(
        "powi",
        &[R, I],
        R,
        "powi",
        "fn powi(x: Real, n: i32) -> Real {\n\
         \x20   var r = 1.0;\n\
         \x20   for (var e = 0; e < abs(n); e++) { r = r * x; }\n\
         \x20   if (n < 0) { return 1.0 / r; }\n\
         \x20   return r;\n}\n",
    ),
    by_dimension(
        "outer",
        &[V, V],
        M,
        "outer",
        "fn outer(a: VecN, b: VecN) -> MatN { return MatN(a * b.x, a * b.y); }\n",
        "fn outer(a: VecN, b: VecN) -> MatN { return MatN(a * b.x, a * b.y, a * b.z); }\n",
    ),
    // The identity where |det| is not above 1e-12 (NaN included), as `dsl::inverse`.
    by_dimension(
        "inverse",
        &[M],
        M,
        "inverse_or_identity",
        "fn inverse_or_identity(m: MatN) -> MatN {\n\
         \x20   let d = dsl_det(m);\n\
         \x20   if (!(abs(d) > 1e-12)) { return identity(); }\n\
         \x20   return MatN(m[1][1], -m[0][1], -m[1][0], m[0][0]) * (1.0 / d);\n}\n",
        "fn inverse_or_identity(m: MatN) -> MatN {\n\
         \x20   let d = dsl_det(m);\n\
         \x20   if (!(abs(d) > 1e-12)) { return identity(); }\n\
         \x20   let adj = transpose(MatN(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1])));\n\
         \x20   return adj * (1.0 / d);\n}\n",
    ),
    builtin("transpose", &[M], M, "transpose"),
    by_dimension(
        "trace",
        &[M],
        R,
        "trace",
        "fn trace(m: MatN) -> Real { return m[0][0] + m[1][1]; }\n",
        "fn trace(m: MatN) -> Real { return m[0][0] + m[1][1] + m[2][2]; }\n",
    ),
    // The cofactor expansion of `dsl::det`, in its order (`m[c][r]` is row r, column c).
    by_dimension(
        "det",
        &[M],
        R,
        "dsl_det",
        "fn dsl_det(m: MatN) -> Real { return m[0][0] * m[1][1] - m[1][0] * m[0][1]; }\n",
        "fn dsl_det(m: MatN) -> Real {\n\
         \x20   return m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2])\n\
         \x20       - m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2])\n\
         \x20       + m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2]);\n}\n",
    ),
    by_dimension(
        "identity",
        &[],
        M,
        "identity",
        "fn identity() -> MatN { return MatN(1.0, 0.0, 0.0, 1.0); }\n",
        "fn identity() -> MatN { return MatN(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0); }\n",
    ),
    prelude(
        "zero_vector",
        &[],
        V,
        "zero_vector",
        "fn zero_vector() -> VecN { return VecN(); }\n",
    ),
    prelude(
        "zero_matrix",
        &[],
        M,
        "zero_matrix",
        "fn zero_matrix() -> MatN { return MatN(); }\n",
    ),
];

/// The entry a formula calls by `name`.
pub fn find(name: &str) -> Option<&'static MathsFunction> {
    LIBRARY.iter().find(|f| f.name == name)
}

/// The library's names, for messages.
pub fn names() -> String {
    LIBRARY
        .iter()
        .map(|f| f.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// How an argument list reads in a message: `(Vector, Vector)`.
pub fn signature(f: &MathsFunction) -> String {
    let kinds: Vec<String> = f.args.iter().map(|k| format!("{k:?}")).collect();
    format!("({})", kinds.join(", "))
}
