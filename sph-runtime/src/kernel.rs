//! Smoothing kernels. A kernel's shape f(q) and derivative f'(q) are DSL functions (so the
//! GPU gets the same formulas); W(r, h) = sigma_D / h^D f(r / h). A scene's kernel type
//! is one kernel or several (`Mixed`), from which each system takes its own.

use crate::Real;

pub trait Kernel: Copy + Send + Sync + Default + 'static {
    const NAME: &'static str;
    /// Support radius in units of h.
    const SUPPORT: f64;
    /// WGSL names of the shape function and its derivative.
    const SHAPE_FN: &'static str;
    const DERIVATIVE_FN: &'static str;
    fn sigma(dim: usize) -> f64;
    fn shape<T: Real>(q: T) -> T;
    fn shape_derivative<T: Real>(q: T) -> T;
    /// f'(q) / q, the factor of r_ab in grad W (with norm_dw / h), where the kernel has it
    /// as a formula of its own (`kernel!`'s `derivative_over_q`): a kernel whose f' has a
    /// factor q saves the division by r per pair that bounds the pair loop. `None`: the
    /// pair loop divides.
    #[inline(always)]
    fn shape_derivative_over_q<T: Real>(_q: T) -> Option<T> {
        None
    }
    /// The WGSL of the shape functions.
    fn wgsl(out: &mut Vec<&'static str>);

    /// The kernels a scene of this kernel type offers its systems (`Mixed` offers two or
    /// more; a kernel offers itself), numbered from 0, the scene's own.
    fn members() -> usize {
        1
    }
    /// The number of kernel type `id` among the members.
    fn member_index(id: std::any::TypeId) -> Option<usize> {
        (id == std::any::TypeId::of::<Self>()).then_some(0)
    }
    /// Calls `v.visit::<M>()` with member `member` as `M`: a loop written once, generic
    /// over the kernel, runs with the one a pass takes, chosen outside the loop.
    fn visit<V: KernelVisitor>(member: usize, v: V) -> V::Output {
        debug_assert_eq!(member, 0, "a kernel is its only member");
        v.visit::<Self>()
    }
}

/// Code generic over a kernel, run with one chosen at run time (`Kernel::visit`).
pub trait KernelVisitor {
    type Output;
    fn visit<K: Kernel>(self) -> Self::Output;
}

/// The kernels of a scene whose systems do not all share one (`Scene<T, D, Mixed<A, B>>`,
/// `Scene::set_kernel`): `A` is the scene's own, every system's unless given `B`.
/// `Mixed<A, Mixed<B, C>>` offers three. Its own constants (`NAME`, `SUPPORT`, `shape`)
/// are `A`'s.
#[derive(Clone, Copy, Debug, Default)]
pub struct Mixed<A, B>(std::marker::PhantomData<(A, B)>);

impl<A: Kernel, B: Kernel> Kernel for Mixed<A, B> {
    const NAME: &'static str = A::NAME;
    const SUPPORT: f64 = A::SUPPORT;
    const SHAPE_FN: &'static str = A::SHAPE_FN;
    const DERIVATIVE_FN: &'static str = A::DERIVATIVE_FN;
    fn sigma(dim: usize) -> f64 {
        A::sigma(dim)
    }
    #[inline(always)]
    fn shape<T: Real>(q: T) -> T {
        A::shape(q)
    }
    #[inline(always)]
    fn shape_derivative<T: Real>(q: T) -> T {
        A::shape_derivative(q)
    }
    #[inline(always)]
    fn shape_derivative_over_q<T: Real>(q: T) -> Option<T> {
        A::shape_derivative_over_q(q)
    }
    fn wgsl(out: &mut Vec<&'static str>) {
        A::wgsl(out)
    }
    fn members() -> usize {
        A::members() + B::members()
    }
    fn member_index(id: std::any::TypeId) -> Option<usize> {
        A::member_index(id).or_else(|| B::member_index(id).map(|i| i + A::members()))
    }
    fn visit<V: KernelVisitor>(member: usize, v: V) -> V::Output {
        if member < A::members() {
            A::visit(member, v)
        } else {
            B::visit(member - A::members(), v)
        }
    }
}

/// What the passes and the GPU need of a member kernel at a smoothing length, without its
/// type: its name, h, support radius and the factors of W and dW/dr.
#[derive(Clone, Copy, Debug)]
pub struct KernelNumbers {
    pub member: usize,
    pub name: &'static str,
    pub h: f64,
    pub radius: f64,
    pub norm_w: f64,
    pub norm_dw: f64,
    shape: fn(f64) -> f64,
    shape_derivative: fn(f64) -> f64,
}

impl KernelNumbers {
    /// Member `member` of `K` at smoothing length `h`, in precision `T` (the radius as the
    /// CPU's loops compare it).
    pub fn of<K: Kernel, T: Real>(member: usize, h: f64, dim: usize) -> Self {
        struct Numbers<T>(usize, f64, usize, std::marker::PhantomData<T>);
        impl<T: Real> KernelVisitor for Numbers<T> {
            type Output = KernelNumbers;
            fn visit<M: Kernel>(self) -> KernelNumbers {
                let k = KernelAt::<M, T>::new(self.1, self.2);
                let (w, dw) = k.norms();
                KernelNumbers {
                    member: self.0,
                    name: M::NAME,
                    h: self.1,
                    radius: k.radius.f64(),
                    norm_w: w.f64(),
                    norm_dw: dw.f64(),
                    shape: M::shape::<f64>,
                    shape_derivative: M::shape_derivative::<f64>,
                }
            }
        }
        K::visit(
            member,
            Numbers::<T>(member, h, dim, std::marker::PhantomData),
        )
    }

    /// The support radius in precision `T`, as the CPU's loops compare it.
    pub fn radius_in<T: Real>(&self) -> T {
        T::of(self.radius)
    }

    /// W(r), in f64 (for probes and diagnostics; the loops use `KernelAt`).
    pub fn w(&self, r: f64) -> f64 {
        self.norm_w * (self.shape)(r * (1.0 / self.h))
    }

    /// dW/dr, in f64.
    pub fn dw(&self, r: f64) -> f64 {
        self.norm_dw * (self.shape_derivative)(r * (1.0 / self.h))
    }
}

/// `lattice_requirement` of member `member` of `K`.
pub fn member_lattice_requirement<K: Kernel>(member: usize, dim: usize) -> (f64, usize) {
    struct Requirement(usize);
    impl KernelVisitor for Requirement {
        type Output = (f64, usize);
        fn visit<M: Kernel>(self) -> (f64, usize) {
            lattice_requirement::<M>(self.0)
        }
    }
    K::visit(member, Requirement(dim))
}

/// The support radius of member `member` of `K`, in units of h.
pub fn member_support<K: Kernel>(member: usize) -> f64 {
    struct Support;
    impl KernelVisitor for Support {
        type Output = f64;
        fn visit<M: Kernel>(self) -> f64 {
            M::SUPPORT
        }
    }
    K::visit(member, Support)
}

/// Declares a kernel from two `#[sph::function]`s (see `sph-methods/src/kernels`), and
/// optionally a third, f'(q) / q written without a division (`Kernel::shape_derivative_over_q`).
#[macro_export]
macro_rules! kernel {
    ($(#[$m:meta])* $vis:vis struct $name:ident {
        name: $n:literal, support: $s:expr, sigma_2d: $s2:expr, sigma_3d: $s3:expr,
        shape: $f:ident, derivative: $df:ident $(, derivative_over_q: $dq:ident)? $(,)?
    }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, Default)]
        $vis struct $name;
        impl $crate::Kernel for $name {
            const NAME: &'static str = $n;
            const SUPPORT: f64 = $s;
            const SHAPE_FN: &'static str = stringify!($f);
            const DERIVATIVE_FN: &'static str = stringify!($df);
            fn sigma(dim: usize) -> f64 {
                if dim == 2 { $s2 } else if dim == 3 { $s3 } else { panic!("kernels are defined in 2D and 3D") }
            }
            #[inline(always)]
            fn shape<T: $crate::Real>(q: T) -> T { $f(q) }
            #[inline(always)]
            fn shape_derivative<T: $crate::Real>(q: T) -> T { $df(q) }
            $(
                #[inline(always)]
                fn shape_derivative_over_q<T: $crate::Real>(q: T) -> Option<T> { Some($dq(q)) }
            )?
            fn wgsl(out: &mut Vec<&'static str>) {
                <$f as $crate::WgslFunction>::collect(out);
                <$df as $crate::WgslFunction>::collect(out);
            }
        }
    };
}

/// A kernel at a given smoothing length, with its normalisation folded in.
#[derive(Clone, Copy, Debug)]
pub struct KernelAt<K, T> {
    pub h: T,
    pub radius: T,
    inv_h: T,
    norm_w: T,
    norm_dw: T,
    norm_dw_over_h: T,
    _k: std::marker::PhantomData<K>,
}

impl<K: Kernel, T: Real> KernelAt<K, T> {
    pub fn new(h: f64, dim: usize) -> Self {
        let norm = K::sigma(dim) / h.powi(dim as i32);
        KernelAt {
            h: T::of(h),
            radius: T::of(K::SUPPORT * h),
            inv_h: T::of(1.0 / h),
            norm_w: T::of(norm),
            norm_dw: T::of(norm / h),
            norm_dw_over_h: T::of(norm / (h * h)),
            _k: std::marker::PhantomData,
        }
    }
    #[inline(always)]
    pub fn w(&self, r: T) -> T {
        self.norm_w * K::shape(r * self.inv_h)
    }
    /// dW/dr.
    #[inline(always)]
    pub fn dw(&self, r: T) -> T {
        self.norm_dw * K::shape_derivative(r * self.inv_h)
    }
    /// dW/dr / r, the factor of r_ab in grad W (r > 0): without a division where the
    /// kernel has f'(q) / q of its own.
    #[inline(always)]
    pub fn dw_over_r(&self, r: T) -> T {
        match K::shape_derivative_over_q(r * self.inv_h) {
            Some(g) => self.norm_dw_over_h * g,
            None => self.dw(r) / r,
        }
    }
    /// The factors of W = norm_w f(r / h) and dW/dr = norm_dw f'(r / h), for the GPU.
    pub fn norms(&self) -> (T, T) {
        (self.norm_w, self.norm_dw)
    }
}

/// The smallest h / dp at which kernel `K` sums to one within 5 % over a square (cubic)
/// lattice of spacing dp, at that h / dp and every larger one up to 2.5, and the number of
/// lattice points (the particle itself included) its support then holds. Fewer neighbours
/// than that and no placement of particles gives an SPH sum of useful accuracy.
/// Wendland C2: 0.95 and 9 in 2D, 27 in 3D; cubic spline 0.75 and 9, 19; quintic 0.65 and
/// 9, 33 (the kernel tests check these).
pub fn lattice_requirement<K: Kernel>(dim: usize) -> (f64, usize) {
    let lattice = |hq: f64| {
        let n = (K::SUPPORT * hq).ceil() as i64;
        let norm = K::sigma(dim) / hq.powi(dim as i32);
        let (mut sum, mut count) = (0.0, 0);
        let range = || -n..=n;
        let mut visit = |r2: i64| {
            let q = (r2 as f64).sqrt() / hq;
            if q < K::SUPPORT {
                sum += norm * K::shape(q);
                count += 1;
            }
        };
        for i in range() {
            for j in range() {
                if dim == 2 {
                    visit(i * i + j * j);
                } else {
                    for k in range() {
                        visit(i * i + j * j + k * k);
                    }
                }
            }
        }
        (sum, count)
    };
    let mut best = (2.5, lattice(2.5).1);
    for step in (0..=40).rev() {
        let hq = 0.5 + 0.05 * step as f64;
        let (sum, count) = lattice(hq);
        if (sum - 1.0).abs() >= 0.05 {
            break;
        }
        best = ((hq * 100.0).round() / 100.0, count);
    }
    best
}
