//! The maths library that formulas call, on the CPU. Every operator of a formula goes
//! through these functions so that a formula that mixes kinds (a real plus a vector, say)
//! is rejected at the user's operator with a message in the DSL's terms.
//! The library's table (`maths::LIBRARY`) names each function, its kinds and its WGSL (a
//! built-in, or a prelude function that follows the one here); `gpu::maths_check` tests
//! that both backends agree on every entry.

use crate::{Matrix, Real, Vector};
use nalgebra::SMatrix;

/// The additive identity of reals, vectors and matrices.
pub trait Zero {
    fn zero() -> Self;
}
impl<T: Real> Zero for T {
    #[inline(always)]
    fn zero() -> Self {
        T::of(0.0)
    }
}
impl<T: Real, const R: usize, const C: usize> Zero for SMatrix<T, R, C> {
    #[inline(always)]
    fn zero() -> Self {
        SMatrix::zeros()
    }
}

/// The value a `#[param]` starts with: its declared default, or unset (`Real::unset`, a
/// NaN of its own), so that `Scene::prepare` can refuse a scene whose terms read a
/// parameter nobody set (a silent zero gave `powf(x, 1 / 0)` for a wall's forgotten gamma).
pub trait Unset {
    fn unset() -> Self;
    fn with_default(value: f64) -> Self;
}
impl<T: Real> Unset for T {
    fn unset() -> Self {
        T::unset()
    }
    fn with_default(value: f64) -> Self {
        T::of(value)
    }
}
impl<T: Real, const R: usize, const C: usize> Unset for SMatrix<T, R, C> {
    fn unset() -> Self {
        SMatrix::repeat(T::unset())
    }
    fn with_default(value: f64) -> Self {
        SMatrix::repeat(T::of(value))
    }
}

/// The velocity `k.v_ab` reads on each side of a pair: a system's field `v` (its
/// `#[velocity]`, or a wall's `#[aux(or_zero)] v`). The system macro implements it for
/// every system with a vector field `v`.
#[diagnostic::on_unimplemented(
    message = "`k.v_ab` needs a vector field `v` in both systems of the pair, and `{Self}` has none",
    label = "`k.v_ab` is v_a - v_b",
    note = "give the system a `#[velocity] v: Vector` (a wall: `#[aux(or_zero)] v: Vector`), or write the formula without `k.v_ab`"
)]
pub trait PairVelocity<T: Real, const D: usize> {
    /// # Safety
    /// `i` is a particle of the system the views were taken of.
    unsafe fn pair_velocity(&self, i: usize) -> SMatrix<T, D, 1>;
}

/// Component `i` of a vector (`v[i]` in a formula).
#[inline(always)]
pub fn component<T: Real, const D: usize>(v: SMatrix<T, D, 1>, i: usize) -> T {
    v[i]
}

/// Entry (row `i`, column `j`) of a matrix (`m[(i, j)]` in a formula).
#[inline(always)]
pub fn entry<T: Real, const D: usize>(m: SMatrix<T, D, D>, i: usize, j: usize) -> T {
    m[(i, j)]
}

/// A literal in a formula, converted to the scene's precision.
#[inline(always)]
pub fn lit<T: Real>(v: f64) -> T {
    T::of(v)
}

macro_rules! binary_trait {
    ($tr:ident, $f:ident, $msg:literal, $label:literal) => {
        #[diagnostic::on_unimplemented(message = $msg, label = $label)]
        pub trait $tr<Rhs> {
            type Out;
            fn $f(self, rhs: Rhs) -> Self::Out;
        }
        #[inline(always)]
        pub fn $f<L: $tr<R>, R>(l: L, r: R) -> L::Out {
            l.$f(r)
        }
    };
}
binary_trait!(
    DslAdd,
    add,
    "a formula cannot add `{Rhs}` to `{Self}`",
    "both sides of `+` or `-` must be of one kind: two reals, two vectors or two matrices"
);
binary_trait!(
    DslSub,
    sub,
    "a formula cannot subtract `{Rhs}` from `{Self}`",
    "both sides of `-` must be of one kind: two reals, two vectors or two matrices"
);
binary_trait!(
    DslMul,
    mul,
    "a formula cannot multiply `{Self}` by `{Rhs}`",
    "`*` takes a real and anything, a matrix and a vector, or two matrices; for two vectors write `dot(u, v)` or `outer(u, v)`"
);
binary_trait!(
    DslDiv,
    div,
    "a formula cannot divide `{Self}` by `{Rhs}`",
    "`/` divides a real or a vector by a real; for a matrix write `(1.0 / x) * m`"
);

macro_rules! same_kind {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<T: Real> $tr<T> for T {
            type Out = T;
            #[inline(always)]
            fn $f(self, r: T) -> T { self $op r }
        }
        impl<T: Real, const R: usize, const C: usize> $tr<SMatrix<T, R, C>> for SMatrix<T, R, C> {
            type Out = SMatrix<T, R, C>;
            #[inline(always)]
            fn $f(self, r: Self) -> Self { self $op r }
        }
    };
}
same_kind!(DslAdd, add, +);
same_kind!(DslSub, sub, -);

/// A second operand type no formula produces. With one impl per left-hand kind, the
/// compiler would infer the right-hand side from it and report a type mismatch; with two,
/// it reports the trait's own message at the user's operator ("a formula cannot add ...").
pub enum NotAKind {}
macro_rules! second_impl {
    ($($tr:ident $f:ident),*) => {$(
        impl<T: Real> $tr<NotAKind> for T {
            type Out = T;
            fn $f(self, r: NotAKind) -> T { match r {} }
        }
        impl<T: Real, const R: usize, const C: usize> $tr<NotAKind> for SMatrix<T, R, C> {
            type Out = Self;
            fn $f(self, r: NotAKind) -> Self { match r {} }
        }
    )*};
}
second_impl!(DslAdd add, DslSub sub, DslDiv div);

impl<T: Real> DslMul<T> for T {
    type Out = T;
    #[inline(always)]
    fn mul(self, r: T) -> T {
        self * r
    }
}
impl<T: Real, const R: usize, const C: usize> DslMul<SMatrix<T, R, C>> for T {
    type Out = SMatrix<T, R, C>;
    #[inline(always)]
    fn mul(self, r: SMatrix<T, R, C>) -> SMatrix<T, R, C> {
        r * self
    }
}
impl<T: Real, const R: usize, const C: usize> DslMul<T> for SMatrix<T, R, C> {
    type Out = SMatrix<T, R, C>;
    #[inline(always)]
    fn mul(self, r: T) -> Self {
        self * r
    }
}
/// Matrix times vector and matrix times matrix (a vector is a one-column matrix).
impl<T: Real, const R: usize, const C: usize, const C2: usize> DslMul<SMatrix<T, C, C2>>
    for SMatrix<T, R, C>
{
    type Out = SMatrix<T, R, C2>;
    #[inline(always)]
    fn mul(self, r: SMatrix<T, C, C2>) -> SMatrix<T, R, C2> {
        self * r
    }
}
impl<T: Real> DslDiv<T> for T {
    type Out = T;
    #[inline(always)]
    fn div(self, r: T) -> T {
        self / r
    }
}
/// A vector over a real (not a matrix: WGSL has no matrix division).
impl<T: Real, const R: usize> DslDiv<T> for SMatrix<T, R, 1> {
    type Out = SMatrix<T, R, 1>;
    #[inline(always)]
    fn div(self, r: T) -> Self {
        self / r
    }
}

#[diagnostic::on_unimplemented(message = "a formula cannot negate `{Self}`")]
pub trait DslNeg {
    fn neg(self) -> Self;
}
impl<T: Real> DslNeg for T {
    #[inline(always)]
    fn neg(self) -> T {
        -self
    }
}
impl<T: Real, const R: usize, const C: usize> DslNeg for SMatrix<T, R, C> {
    #[inline(always)]
    fn neg(self) -> Self {
        -self
    }
}
#[inline(always)]
pub fn neg<X: DslNeg>(x: X) -> X {
    x.neg()
}

/// What an update writes through when it writes a field given once (#[constant],
/// #[reference]), and a system's #[param]. Both take every operation a writable field
/// takes but are not `Writable`, so the one error the compiler gives is `Writable`'s
/// message, at the user's field.
#[derive(Clone, Copy)]
#[repr(transparent)]
pub struct GivenOnce<T>(pub T);
#[derive(Clone, Copy)]
#[repr(transparent)]
pub struct SystemParameter<T>(pub T);

#[diagnostic::on_unimplemented(
    message = "a formula cannot write this field: it is a `{Self}`",
    label = "written here",
    note = "#[constant] and #[reference] fields are given once, and a #[param] is set by the scene for the whole system; compute the value into an #[aux] field, or declare the field #[state] if it evolves in time"
)]
pub trait Writable {}
impl<T: Real> Writable for T {}
impl<T: Real, const R: usize, const C: usize> Writable for SMatrix<T, R, C> {}

/// `field = value`: the value must be of the field's kind.
#[diagnostic::on_unimplemented(
    message = "a formula cannot store `{R}` in a field of kind `{Self}`",
    label = "the value is not of this field's kind (real, vector or matrix)"
)]
pub trait Assign<R> {
    fn assign(&mut self, r: R);
}
impl<T: Real> Assign<T> for T {
    #[inline(always)]
    fn assign(&mut self, r: T) {
        *self = r;
    }
}
impl<T: Real, const R: usize, const C: usize> Assign<SMatrix<T, R, C>> for SMatrix<T, R, C> {
    #[inline(always)]
    fn assign(&mut self, r: Self) {
        *self = r;
    }
}
impl<T: Real> Assign<NotAKind> for T {
    fn assign(&mut self, r: NotAKind) {
        match r {}
    }
}
impl<T: Real, const R: usize, const C: usize> Assign<NotAKind> for SMatrix<T, R, C> {
    fn assign(&mut self, r: NotAKind) {
        match r {}
    }
}
macro_rules! read_only {
    ($($w:ident),*) => {$(
        impl<X: Copy> Assign<X> for $w<X> {
            fn assign(&mut self, r: X) {
                self.0 = r;
            }
        }
        read_only!(@ops $w, DslAdd add, DslSub sub, DslMul mul);
    )*};
    (@ops $w:ident, $($tr:ident $f:ident),*) => {$(
        impl<X: $tr<R, Out = X>, R> $tr<R> for $w<X> {
            type Out = $w<X>;
            fn $f(self, r: R) -> Self {
                $w(self.0.$f(r))
            }
        }
    )*};
}
read_only!(GivenOnce, SystemParameter);

/// `field = value` in an update.
#[inline(always)]
pub fn store<L: Writable + Assign<R>, R>(l: &mut L, r: R) {
    l.assign(r);
}
#[inline(always)]
pub fn add_assign<L: Writable + DslAdd<R, Out = L> + Copy, R>(l: &mut L, r: R) {
    *l = l.add(r);
}
#[inline(always)]
pub fn sub_assign<L: Writable + DslSub<R, Out = L> + Copy, R>(l: &mut L, r: R) {
    *l = l.sub(r);
}
#[inline(always)]
pub fn mul_assign<L: Writable + DslMul<R, Out = L> + Copy, R>(l: &mut L, r: R) {
    *l = l.mul(r);
}

macro_rules! compare {
    ($($f:ident $op:tt),*) => {$(
        #[inline(always)]
        pub fn $f<T: Real>(a: T, b: T) -> bool { a $op b }
    )*};
}
compare!(lt <, le <=, gt >, ge >=, eq ==, ne !=);

macro_rules! unary_real {
    ($($f:ident => $m:ident),*) => {$(
        #[inline(always)]
        pub fn $f<T: Real>(x: T) -> T { x.$m() }
    )*};
}
unary_real!(sqrt => sqrt, abs => abs, exp => exp, ln => ln, sin => sin, cos => cos, tanh => tanh);

/// `b` where `b < a`, else `a` (so NaN in `a` wins, NaN in `b` does not), as the WGSL
/// prelude's `dsl_min` (and `max`, `clamp` alike).
#[inline(always)]
pub fn min<T: Real>(a: T, b: T) -> T {
    if b < a {
        b
    } else {
        a
    }
}
#[inline(always)]
pub fn max<T: Real>(a: T, b: T) -> T {
    if b > a {
        b
    } else {
        a
    }
}
#[inline(always)]
pub fn clamp<T: Real>(x: T, lo: T, hi: T) -> T {
    min(max(x, lo), hi)
}
#[inline(always)]
pub fn powf<T: Real>(x: T, y: T) -> T {
    x.powf(y)
}
#[inline(always)]
pub fn powi<T: Real>(x: T, n: i32) -> T {
    x.powi(n)
}
#[inline(always)]
pub fn dot<T: Real, const D: usize>(a: Vector<T, D>, b: Vector<T, D>) -> T {
    a.dot(&b)
}
#[inline(always)]
pub fn norm<T: Real, const D: usize>(a: Vector<T, D>) -> T {
    a.norm()
}
#[inline(always)]
pub fn norm2<T: Real, const D: usize>(a: Vector<T, D>) -> T {
    a.norm_squared()
}
#[inline(always)]
pub fn outer<T: Real, const D: usize>(a: Vector<T, D>, b: Vector<T, D>) -> Matrix<T, D> {
    a * b.transpose()
}
/// The inverse, or the identity where the matrix is singular (a particle with too few
/// neighbours keeps its uncorrected gradient), a NaN determinant included; the WGSL prelude
/// does the same.
#[inline(always)]
pub fn inverse<T: Real, const D: usize>(m: Matrix<T, D>) -> Matrix<T, D> {
    let d = det(m);
    // (written so that a NaN determinant also takes the identity)
    if d.abs().partial_cmp(&T::of(1e-12)) != Some(std::cmp::Ordering::Greater) {
        return Matrix::identity();
    }
    // The adjugate over the determinant, as the WGSL prelude computes it.
    let mut inv = Matrix::<T, D>::zeros();
    match D {
        1 => inv[(0, 0)] = T::one(),
        // (scaled by 1/d below)
        2 => {
            inv[(0, 0)] = m[(1, 1)];
            inv[(0, 1)] = -m[(0, 1)];
            inv[(1, 0)] = -m[(1, 0)];
            inv[(1, 1)] = m[(0, 0)];
        }
        3 => {
            for r in 0..3 {
                for c in 0..3 {
                    let (r1, r2) = ((c + 1) % 3, (c + 2) % 3);
                    let (c1, c2) = ((r + 1) % 3, (r + 2) % 3);
                    inv[(r, c)] = m[(r1, c1)] * m[(r2, c2)] - m[(r1, c2)] * m[(r2, c1)];
                }
            }
        }
        _ => panic!("the DSL works in 1, 2 and 3 dimensions"),
    }
    inv / d
}
#[inline(always)]
pub fn transpose<T: Real, const D: usize>(m: Matrix<T, D>) -> Matrix<T, D> {
    m.transpose()
}
#[inline(always)]
pub fn trace<T: Real, const D: usize>(m: Matrix<T, D>) -> T {
    m.trace()
}
#[inline(always)]
pub fn det<T: Real, const D: usize>(m: Matrix<T, D>) -> T {
    match D {
        1 => m[(0, 0)],
        2 => m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)],
        3 => {
            m[(0, 0)] * (m[(1, 1)] * m[(2, 2)] - m[(1, 2)] * m[(2, 1)])
                - m[(0, 1)] * (m[(1, 0)] * m[(2, 2)] - m[(1, 2)] * m[(2, 0)])
                + m[(0, 2)] * (m[(1, 0)] * m[(2, 1)] - m[(1, 1)] * m[(2, 0)])
        }
        _ => panic!("the DSL works in 1, 2 and 3 dimensions"),
    }
}
#[inline(always)]
pub fn identity<T: Real, const D: usize>() -> Matrix<T, D> {
    Matrix::identity()
}
#[inline(always)]
pub fn zero_vector<T: Real, const D: usize>() -> Vector<T, D> {
    Vector::zeros()
}
#[inline(always)]
pub fn zero_matrix<T: Real, const D: usize>() -> Matrix<T, D> {
    Matrix::zeros()
}
