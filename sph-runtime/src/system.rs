//! The traits the DSL macros implement: particle systems, pair terms, updates, functions.

use crate::{Matrix, Real, Vector};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    Position,
    Velocity,
    /// The velocity particles move with where a term computes it (transport velocity).
    Advection,
    /// The initial positions, where pair terms with `k: &InitialPair` take their geometry.
    Reference,
    State,
    Derivative,
    Aux,
    Constant,
    Param,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FieldKind {
    Scalar,
    Vector,
    Matrix,
}

impl FieldKind {
    /// Reals per particle in `dim` dimensions.
    pub fn components(self, dim: usize) -> usize {
        match self {
            FieldKind::Scalar => 1,
            FieldKind::Vector => dim,
            FieldKind::Matrix => dim * dim,
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub struct FieldInfo {
    pub name: &'static str,
    pub role: Role,
    pub kind: FieldKind,
    /// An auxiliary field that reads as zero (or the values given, or what a later pass
    /// of the last evaluation wrote) where no earlier pass writes it (`#[aux(or_zero)]`): a
    /// wall's velocity, zero unless a no-slip pass sets it; a solid's last acceleration.
    /// Any other auxiliary field must be written by an earlier pass before a pass reads it.
    pub or_zero: bool,
    /// The per-contact field this field is a slot of (`#[contact(slots = S)] xi` gives the
    /// values `xi_0..`, their keys `xi_key_0..`, both of group `xi`, and the rates
    /// `d_xi_0..` of group `d_xi`); empty for any other field. Terms name the group.
    pub group: &'static str,
}

impl FieldInfo {
    /// Data given once and never written by a scene's terms.
    pub fn is_given(&self) -> bool {
        matches!(self.role, Role::Constant | Role::Reference)
    }
    pub fn per_particle(&self) -> bool {
        self.role != Role::Param
    }
}

/// The index of the derivative `d_<name>` the system macro adds for an integrated field.
pub fn derivative_index(fields: &[FieldInfo], field: usize) -> Option<usize> {
    let name = format!("d_{}", fields[field].name);
    fields.iter().position(|g| g.name == name)
}

/// A field's data, as output and checks see it.
pub enum FieldData<'a, T: Real, const D: usize> {
    Scalar(&'a [T]),
    Vector(&'a [Vector<T, D>]),
    Matrix(&'a [Matrix<T, D>]),
    ParamScalar(T),
    ParamVector(Vector<T, D>),
    Missing,
}

pub enum FieldDataMut<'a, T: Real, const D: usize> {
    Scalar(&'a mut Vec<T>),
    Vector(&'a mut Vec<Vector<T, D>>),
    Matrix(&'a mut Vec<Matrix<T, D>>),
    Missing,
}

impl<'a, T: Real, const D: usize> FieldData<'a, T, D> {
    /// Every real of a per-particle field, particle after particle (empty for parameters
    /// and missing fields).
    pub fn as_reals(&self) -> &'a [T] {
        // nalgebra's fixed-size vectors and matrices are arrays of T (repr(C)), so a slice of
        // them is a slice of reals.
        match *self {
            FieldData::Scalar(v) => v,
            FieldData::Vector(v) => unsafe {
                std::slice::from_raw_parts(v.as_ptr() as *const T, v.len() * D)
            },
            FieldData::Matrix(v) => unsafe {
                std::slice::from_raw_parts(v.as_ptr() as *const T, v.len() * D * D)
            },
            _ => &[],
        }
    }
}

impl<'a, T: Real, const D: usize> FieldDataMut<'a, T, D> {
    /// Every real of a per-particle field, particle after particle, to write (empty for a
    /// missing field); as `FieldData::as_reals`.
    pub fn into_reals(self) -> &'a mut [T] {
        match self {
            FieldDataMut::Scalar(v) => v,
            FieldDataMut::Vector(v) => unsafe {
                std::slice::from_raw_parts_mut(v.as_mut_ptr() as *mut T, v.len() * D)
            },
            FieldDataMut::Matrix(v) => unsafe {
                std::slice::from_raw_parts_mut(v.as_mut_ptr() as *mut T, v.len() * D * D)
            },
            FieldDataMut::Missing => &mut [],
        }
    }
}

impl<T: Real, const D: usize> FieldData<'_, T, D> {
    /// Number of reals per particle and the i-th particle's values (row-major for matrices).
    pub fn components(&self) -> usize {
        match self {
            FieldData::Scalar(_) | FieldData::ParamScalar(_) => 1,
            FieldData::Vector(_) | FieldData::ParamVector(_) => D,
            FieldData::Matrix(_) => D * D,
            FieldData::Missing => 0,
        }
    }
    pub fn len(&self) -> usize {
        match self {
            FieldData::Scalar(v) => v.len(),
            FieldData::Vector(v) => v.len(),
            FieldData::Matrix(v) => v.len(),
            _ => 0,
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Component `c` of particle `i` (for matrices: row-major).
    #[inline]
    pub fn get(&self, i: usize, c: usize) -> T {
        match self {
            FieldData::Scalar(v) => v[i],
            FieldData::Vector(v) => v[i][c],
            FieldData::Matrix(v) => v[i][(c / D, c % D)],
            FieldData::ParamScalar(x) => *x,
            FieldData::ParamVector(x) => x[c],
            FieldData::Missing => T::zero(),
        }
    }
    /// Whether every value is finite: the watchdog's test after every pass and step, a
    /// branch-free scan over the reals that the compiler vectorises (the search for the
    /// first bad value, `first_non_finite`, runs only when it fails).
    pub fn all_finite(&self) -> bool {
        use rayon::prelude::*;
        match self {
            FieldData::ParamScalar(x) => x.is_finite(),
            FieldData::ParamVector(x) => x.iter().all(|c| c.is_finite()),
            _ => self
                .as_reals()
                .par_chunks(1 << 14)
                .all(|c| c.iter().fold(true, |ok, x| ok & x.is_finite())),
        }
    }

    /// The first particle with a non-finite component, if any.
    pub fn first_non_finite(&self) -> Option<(usize, T)> {
        use rayon::prelude::*;
        if self.all_finite() {
            return None;
        }
        let c = self.components();
        (0..self.len())
            .into_par_iter()
            .with_min_len(4096)
            .find_map_first(|i| {
                (0..c)
                    .map(|k| self.get(i, k))
                    .find(|x| !x.is_finite())
                    .map(|x| (i, x))
            })
    }
}

/// Struct-of-arrays storage generated by `#[sph::system]`.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a particle system",
    label = "a pair or update names particle systems only",
    note = "declare the type with #[sph::system], or name one of the systems it lists"
)]
pub trait ParticleSystem<T: Real, const D: usize>: Send + Sync + 'static {
    const TYPE_NAME: &'static str;
    /// Fields in declaration order, then the derivatives; the index is the field's id.
    const FIELDS: &'static [FieldInfo];
    type Ptrs: Copy + Send + Sync;
    type Acc: Copy;
    /// `PAIR_BATCH` pairs' contributions, a field per array.
    type AccBatch;
    /// `PAIR_BATCH` neighbours' fields, copied out of the storage, a field per array.
    type Stage;

    fn len(&self) -> usize;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    fn positions(&self) -> &[Vector<T, D>];
    fn ptrs(&mut self) -> Self::Ptrs;
    /// # Safety
    /// `i` is in range and the position field is allocated.
    unsafe fn position(p: &Self::Ptrs, i: usize) -> Vector<T, D>;
    /// # Safety
    /// `i` is in range and the velocity field (if any) is allocated.
    unsafe fn velocity(p: &Self::Ptrs, i: usize) -> Option<Vector<T, D>>;
    /// The reference (initial) position; the position in systems without a `#[reference]`
    /// field (never asked: `InitialPair` terms require `HasReference`).
    /// # Safety
    /// `i` is in range and the field is allocated.
    unsafe fn reference(p: &Self::Ptrs, i: usize) -> Vector<T, D>;
    fn acc_zero() -> Self::Acc;
    /// Adds the accumulated values of the fields in `mask` into particle `i`'s slots.
    /// # Safety
    /// `i` is in range, the fields in `mask` are allocated, and no other thread writes
    /// particle `i` at the same time.
    unsafe fn acc_add(p: &Self::Ptrs, i: usize, acc: &Self::Acc, mask: FieldMask);
    /// Stores one pair's contributions `c` in slot `k` of a batch, for the fields in
    /// `mask`: a field per array, so that a loop over pairs stores each field's values
    /// side by side and vectorises.
    /// # Safety
    /// `batch` is valid for writes and `k < PAIR_BATCH`.
    unsafe fn acc_store(batch: *mut Self::AccBatch, k: usize, c: &Self::Acc, mask: FieldMask);
    /// Adds the first `m` slots of a batch to `acc`, in order, for the fields in `mask`.
    /// # Safety
    /// Those slots of those fields were stored.
    unsafe fn acc_merge(
        acc: &mut Self::Acc,
        batch: *const Self::AccBatch,
        m: usize,
        mask: FieldMask,
    );
    /// Copies the fields in `mask` of particles `js[..m]` into a stage's first `m` slots,
    /// so that a loop over a batch of pairs reads its neighbours' fields at consecutive
    /// addresses of its own (which it vectorises) rather than through their indices.
    /// # Safety
    /// `stage` is valid for writes, `js[..m]` are particles of `p`, `m <= PAIR_BATCH`.
    unsafe fn stage(
        p: &Self::Ptrs,
        stage: *mut Self::Stage,
        js: *const u32,
        m: usize,
        mask: FieldMask,
    );
    /// A view of a stage, slot `k` standing for the `k`-th staged particle (the
    /// parameters those of `p`).
    /// # Safety
    /// Only the staged fields' staged slots are read through it, while `stage` lives.
    unsafe fn staged(p: &Self::Ptrs, stage: *mut Self::Stage) -> Self::Ptrs;
    fn allocate(&mut self, field: usize);
    fn is_allocated(&self, field: usize) -> bool;
    fn zero_field(&mut self, field: usize);
    fn field_data(&self, field: usize) -> FieldData<'_, T, D>;
    fn field_data_mut(&mut self, field: usize) -> FieldDataMut<'_, T, D>;
    /// Integrated fields other than the position: `y += dt dy`.
    fn kick(&mut self, dt: T);
    /// The position: `x += dt v`.
    fn drift(&mut self, dt: T);
    /// A low-storage Runge-Kutta stage on every integrated field, the position included.
    fn lsrk_stage(&mut self, a: T, b: T, dt: T);
    /// Reorders, removes and adds particles: slot `s` takes what slot `order[s]` held (zero
    /// where it is `storage::NEW`), in every allocated per-particle field and integrator
    /// register; of an empty system, the fields in the mask `keep` get the new slots.
    fn gather(&mut self, order: &[u32], keep: FieldMask);
    fn max_speed(&self) -> T;

    fn field_index(name: &str) -> Option<usize> {
        Self::FIELDS.iter().position(|f| f.name == name)
    }
}

/// A set of a system's fields, a bit per field in the order of `fields()`: a system has
/// at most `FieldMask::BITS` fields, its derivatives included.
pub type FieldMask = u128;

/// The neighbours a CPU pair loop evaluates together (`ParticleSystem::AccBatch`).
pub const PAIR_BATCH: usize = 64;

/// The geometry of one pair, shared by every term of a fused pass.
#[derive(Clone, Copy, Debug)]
pub struct Pair<T: Real, const D: usize> {
    pub r_ab: Vector<T, D>,
    pub r: T,
    pub w: T,
    pub dw: T,
    pub grad_w: Vector<T, D>,
    pub h: T,
}

/// The pair geometry in the initial configuration (`k: &InitialPair` in a pair term):
/// `r_ab = X_a - X_b` between reference positions, the kernel at the initial distance, and
/// the neighbours of the initial configuration, found once (total Lagrangian methods).
pub type InitialPair<T, const D: usize> = Pair<T, D>;

/// The pair geometry at a point of the particle's own (`k: &PairAt<field>` in a pair
/// term): `r_ab`, `w` and their kin are taken from the particle's vector field `field`
/// (a mirror point, a probe) to its neighbours around that point.
pub type PairAt<T, const D: usize> = Pair<T, D>;

/// A system with a `#[reference]` field, whose terms may use `k: &InitialPair`.
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no `#[reference]` field, so a term with `k: &InitialPair` cannot use it",
    label = "give the system a `#[reference] x0: Vector` field (the initial positions), or take `k: &Pair`"
)]
pub trait HasReference {}

/// A field's value a pair's geometry may be taken at (`k: &PairAt<field>`): a vector.
#[diagnostic::on_unimplemented(
    message = "`k: &PairAt<field>` takes the pair's geometry at a point: the field must be a vector, not a `{Self}` (`T`: a scalar)",
    label = "name a vector field of the particle `a` here (a mirror point, a probe), or take `k: &Pair`"
)]
pub trait PairPoint<T: Real, const D: usize> {}

impl<T: Real, const D: usize> PairPoint<T, D> for Vector<T, D> {}

/// A pairwise interaction generated by `#[sph::pair]`.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a pair interaction between `{A}` and `{B}`",
    label = "declare it with #[sph::pair] fn name(a: &mut A, b: &B, k: &Pair), naming B in the type of `b`"
)]
pub trait PairTerm<T: Real, const D: usize, A: ParticleSystem<T, D>, B: ParticleSystem<T, D>> {
    const NAME: &'static str;
    const READS_A: &'static [&'static str];
    const READS_B: &'static [&'static str];
    const WRITES: &'static [&'static str];
    const USES_W: bool;
    const USES_DW: bool;
    /// The pair geometry is that of the reference configuration (`k: &InitialPair`).
    const INITIAL: bool;
    /// The vector field of `A` the geometry takes the particle's position from
    /// (`k: &PairAt<field>`: the neighbours around that point); `None`: its position.
    const AT: Option<&'static str> = None;
    const WGSL: &'static str;
    fn wgsl_functions(out: &mut Vec<&'static str>);
    /// # Safety
    /// `i` and `j` are in range, the fields read are allocated.
    unsafe fn eval(a: &A::Ptrs, i: usize, b: &B::Ptrs, j: usize, k: &Pair<T, D>, acc: &mut A::Acc);
}

/// A per-particle update generated by `#[sph::update]`.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not an update of `{A}`",
    label = "declare it with #[sph::update] fn name(a: &mut A)"
)]
pub trait UpdateTerm<T: Real, const D: usize, A: ParticleSystem<T, D>> {
    const NAME: &'static str;
    const READS: &'static [&'static str];
    const WRITES: &'static [&'static str];
    const WGSL: &'static str;
    fn wgsl_functions(out: &mut Vec<&'static str>);
    /// # Safety
    /// `i` is in range, the fields used are allocated, no other thread touches particle `i`.
    unsafe fn eval(a: &A::Ptrs, i: usize);
}

/// What a step limit knows of the step beside its particle (`k: &Step`).
#[derive(Clone, Copy, Debug)]
pub struct Step<T: Real> {
    /// The smoothing length.
    pub h: T,
    /// The run's CFL number (`StepSize::cfl`); infinite where a run wants only the bounds
    /// that do not scale with it (the adaptive integrator's ceiling).
    pub cfl: T,
}

/// A bound on the step size at one particle, generated by `#[sph::step_limit]`.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a step limit of `{A}`",
    label = "declare it with #[sph::step_limit] fn name(a: &A, k: &Step) -> Real"
)]
pub trait StepLimitTerm<T: Real, const D: usize, A: ParticleSystem<T, D>> {
    const NAME: &'static str;
    const READS: &'static [&'static str];
    const WGSL: &'static str;
    fn wgsl_functions(out: &mut Vec<&'static str>);
    /// # Safety
    /// `i` is in range and the fields read are allocated.
    unsafe fn eval(a: &A::Ptrs, i: usize, k: &Step<T>) -> T;
}

/// A function generated by `#[sph::function]`: its WGSL and that of the functions it calls.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a function of the DSL",
    label = "mark it #[sph::function], or use the maths library (dot, norm, sqrt, max, powf, ...)"
)]
pub trait WgslFunction {
    const WGSL: &'static str;
    fn collect(out: &mut Vec<&'static str>);
}

/// What a term is and needs, for the catalogue of terms (`docs/terms.md`): the systems
/// it lists (the first of each side gives the fields' kinds, `fields_a` and `fields_b`),
/// and the fields it reads and writes. Made by the term macros (`Term::info()`).
#[derive(Clone, Copy, Debug)]
pub struct TermInfo {
    /// The formula's name (`pressure_gradient`) and its type's (`PressureGradient`).
    pub name: &'static str,
    pub type_name: &'static str,
    /// "pair", "update" or "step limit".
    pub declaration: &'static str,
    /// The law families a term generic over laws takes (`L: NormalForce`).
    pub laws: &'static [&'static str],
    pub lists_a: &'static [&'static str],
    pub lists_b: &'static [&'static str],
    pub fields_a: &'static [FieldInfo],
    pub fields_b: &'static [FieldInfo],
    pub reads_a: &'static [&'static str],
    pub reads_b: &'static [&'static str],
    pub writes: &'static [&'static str],
    /// The first line of the formula's docs.
    pub summary: &'static str,
}

/// A DSL function that is a law of a family declared with `sph::law!` (`#[sph::function(law
/// = Family)]`): a term generic over the family (`fn contact<L: NormalForce>(...)`) calls
/// it in WGSL by the family's name, `law_<Family>`, which `ALIAS` defines. One pass holds
/// one law of a family.
pub trait Law: WgslFunction + 'static {
    const ALIAS: &'static str;
    fn collect_law(out: &mut Vec<&'static str>) {
        Self::collect(out);
        if !out.contains(&Self::ALIAS) {
            out.push(Self::ALIAS);
        }
    }
}
