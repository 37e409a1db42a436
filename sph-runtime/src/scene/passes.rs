//! The passes of a right-hand side as the plan sees them: the systems they touch, the
//! fields they read and write, their WGSL module.

use super::{PairTerms, Slot, UpdateTerms};
use crate::cpu::CpuPass;
use crate::kernel::KernelVisitor;
use crate::periodic::Periodic;
use crate::system::{FieldInfo, ParticleSystem};
use crate::{FieldMask, Kernel, Real};
use std::any::Any;
use std::marker::PhantomData;

/// One step of a right-hand-side evaluation.
/// What the plan knows of it; how the CPU runs it is `cpu::CpuPass`, how the GPU does its
/// WGSL module.
pub trait Pass<T: Real, const D: usize, K: Kernel>: CpuPass<T, D, K> + Send + Sync {
    /// Human-readable: `pair fluid <- wall: continuity, momentum`.
    fn describe(&self, slots: &[Slot<T, D>]) -> String;
    fn term_names(&self) -> Vec<&'static str>;
    /// The WGSL compute module of this pass: only its terms, the functions they call, its
    /// kernel's shape and the layout of the systems they touch (and the periodic box of a
    /// periodic scene).
    fn wgsl_module(&self, slots: &[Slot<T, D>], periodic: Option<&Periodic>) -> String;
    /// (system, fields) pairs this pass reads and writes.
    fn usage(&self) -> PassUsage;
    fn as_any(&self) -> &dyn Any;
}

pub struct PassUsage {
    pub a: usize,
    pub b: Option<usize>,
    pub reads_a: Vec<&'static str>,
    pub reads_b: Vec<&'static str>,
    pub writes: Vec<&'static str>,
    pub is_pair: bool,
    /// A pair pass in the initial configuration (reference positions, fixed neighbours).
    pub initial: bool,
    /// A pair pass whose terms read the kernel (W or its gradient): an SPH sum, which
    /// needs enough neighbours (`Scene::prepare` checks them).
    pub uses_kernel: bool,
}

/// The types a pair pass is monomorphised over: particle system, neighbour system, terms.
type PairTypes<A, B, P> = PhantomData<fn() -> (A, B, P)>;

pub struct PairPass<A, B, P> {
    pub a: usize,
    pub b: usize,
    pub(crate) _p: PairTypes<A, B, P>,
}

pub struct UpdatePass<A, U> {
    pub a: usize,
    pub(crate) _p: PhantomData<fn() -> (A, U)>,
}

/// The bits of the fields named, a per-contact field's name standing for all its slots
/// (a name no field has sets none); `const`, so that a pair loop knows at compile time
/// which fields its terms write.
pub(crate) const fn mask_of(fields: &[FieldInfo], names: &[&str]) -> FieldMask {
    let mut mask = 0;
    let mut n = 0;
    while n < names.len() {
        let mut f = 0;
        while f < fields.len() {
            let name = names[n].as_bytes();
            if same(fields[f].name.as_bytes(), name) || same(fields[f].group.as_bytes(), name) {
                mask |= 1 << f;
            }
            f += 1;
        }
        n += 1;
    }
    mask
}

/// The names with each per-contact field's name replaced by its slots' fields' (values
/// and keys, or rates), which is how the plan sees what a pass reads and writes.
pub(crate) fn expand_groups(fields: &[FieldInfo], names: Vec<&'static str>) -> Vec<&'static str> {
    let mut out = Vec::with_capacity(names.len());
    for n in names {
        let members: Vec<&'static str> = fields
            .iter()
            .filter(|f| f.group == n && f.name != n)
            .map(|f| f.name)
            .collect();
        if members.is_empty() {
            out.push(n);
        } else {
            out.extend(members);
        }
    }
    out
}

const fn same(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut k = 0;
    while k < a.len() {
        if a[k] != b[k] {
            return false;
        }
        k += 1;
    }
    true
}

pub(crate) fn downcast<S: 'static, T: Real, const D: usize>(slot: &mut Slot<T, D>) -> &mut S {
    slot.system
        .as_any_mut()
        .downcast_mut::<S>()
        .expect("a handle points to a system of its own type")
}

impl<T, const D: usize, K, A, B, P> Pass<T, D, K> for PairPass<A, B, P>
where
    T: Real,
    K: Kernel,
    A: ParticleSystem<T, D>,
    B: ParticleSystem<T, D>,
    P: PairTerms<T, D, A, B>,
{
    fn describe(&self, slots: &[Slot<T, D>]) -> String {
        let (a, b) = (&slots[self.a], &slots[self.b]);
        // Systems of two smoothing lengths or kernels: the pass's (`scene::smoothing`).
        let h = if a.h != b.h || a.kernel != b.kernel {
            let k = super::pair_kernel::<K, T, D>(slots, self.a, self.b);
            format!(" ({}, h = {:e})", k.name, k.h)
        } else {
            String::new()
        };
        format!(
            "pair {} <- {}{h}: {}",
            a.name,
            b.name,
            P::names().join(", ")
        )
    }
    fn term_names(&self) -> Vec<&'static str> {
        P::names()
    }
    fn wgsl_module(&self, slots: &[Slot<T, D>], periodic: Option<&Periodic>) -> String {
        // The module of the pass's kernel (`scene::smoothing`).
        struct Module<'a, P, T, const D: usize>(&'a P, Option<&'a Periodic>, PhantomData<[T; D]>);
        impl<A, B, P, T, const D: usize> KernelVisitor for Module<'_, PairPass<A, B, P>, T, D>
        where
            T: Real,
            A: ParticleSystem<T, D>,
            B: ParticleSystem<T, D>,
            P: PairTerms<T, D, A, B>,
        {
            type Output = String;
            fn visit<M: Kernel>(self) -> String {
                let (mut terms, mut functions) = (Vec::new(), Vec::new());
                P::wgsl(&mut terms, &mut functions);
                crate::wgsl::pair_module::<M>(
                    D,
                    A::FIELDS,
                    B::FIELDS,
                    self.0.a == self.0.b,
                    P::INITIAL,
                    P::AT,
                    &P::names(),
                    &terms,
                    &functions,
                    &P::writes(),
                    self.1,
                )
            }
        }
        let (member, _) = super::pair_smoothing::<K, T, D>(slots, self.a, self.b);
        K::visit(member, Module(self, periodic, PhantomData))
    }
    fn usage(&self) -> PassUsage {
        PassUsage {
            a: self.a,
            b: Some(self.b),
            reads_a: expand_groups(A::FIELDS, P::reads_a()),
            reads_b: expand_groups(B::FIELDS, P::reads_b()),
            writes: expand_groups(A::FIELDS, P::writes()),
            is_pair: true,
            initial: P::INITIAL,
            uses_kernel: P::USES_W || P::USES_DW,
        }
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}

impl<T, const D: usize, K, A, U> Pass<T, D, K> for UpdatePass<A, U>
where
    T: Real,
    K: Kernel,
    A: ParticleSystem<T, D>,
    U: UpdateTerms<T, D, A>,
{
    fn describe(&self, slots: &[Slot<T, D>]) -> String {
        format!("update {}: {}", slots[self.a].name, U::names().join(", "))
    }
    fn term_names(&self) -> Vec<&'static str> {
        U::names()
    }
    fn wgsl_module(&self, _slots: &[Slot<T, D>], _periodic: Option<&Periodic>) -> String {
        let (mut terms, mut functions) = (Vec::new(), Vec::new());
        U::wgsl(&mut terms, &mut functions);
        crate::wgsl::update_module(D, A::FIELDS, &U::names(), &terms, &functions)
    }
    fn usage(&self) -> PassUsage {
        PassUsage {
            a: self.a,
            b: None,
            reads_a: U::reads(),
            reads_b: vec![],
            writes: U::writes(),
            is_pair: false,
            initial: false,
            uses_kernel: false,
        }
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}
