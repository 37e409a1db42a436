//! Smoothing lengths and kernels per system. Each system has its own smoothing length,
//! the scene's unless `set_smoothing_length` gives it another (a structure finer than the
//! fluid around it), and its own kernel among those the scene's kernel type offers (one,
//! or several with `Mixed`; `set_kernel`). A pass between two systems uses the kernel and
//! smoothing length of the one with the larger support: the rule is symmetric, so
//! W_ab = W_ba and the forces two systems exert on each other stay equal and opposite, and
//! a particle of either sees the other over the whole of its own support.

use super::{Handle, Scene, Slot};
use crate::error::{input, Result};
use crate::kernel::{member_support, KernelNumbers};
use crate::neighbors::CellGrid;
use crate::periodic::Periodic;
use crate::{Kernel, Real};

/// The kernel (its member number) and smoothing length of a pass of system `a` over
/// system `b`: those of the system with the larger support; on a tie, of the lower member.
pub(crate) fn pair_smoothing<K: Kernel, T: Real, const D: usize>(
    slots: &[Slot<T, D>],
    a: usize,
    b: usize,
) -> (usize, f64) {
    let support = |s: &Slot<T, D>| member_support::<K>(s.kernel) * s.h;
    let (sa, sb) = (&slots[a], &slots[b]);
    let pick = match support(sa).partial_cmp(&support(sb)) {
        Some(std::cmp::Ordering::Greater) => sa,
        Some(std::cmp::Ordering::Less) => sb,
        _ if sa.kernel <= sb.kernel => sa,
        _ => sb,
    };
    (pick.kernel, pick.h)
}

/// The kernel of a pass of system `a` over system `b` (`pair_smoothing`).
pub(crate) fn pair_kernel<K: Kernel, T: Real, const D: usize>(
    slots: &[Slot<T, D>],
    a: usize,
    b: usize,
) -> KernelNumbers {
    let (member, h) = pair_smoothing::<K, T, D>(slots, a, b);
    KernelNumbers::of::<K, T>(member, h, D)
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// Gives `system` its own smoothing length (it has the scene's until then). A pass
    /// between two systems uses the kernel and h of the one with the larger support.
    pub fn set_smoothing_length<S>(&mut self, system: Handle<S>, h: f64) -> Result<()> {
        if !(h > 0.0 && h.is_finite()) {
            return input(format!(
                "the smoothing length of system `{}` must be positive and finite, got {h}",
                self.slots[system.index].name
            ));
        }
        self.change_smoothing(system.index, |s| s.h = h)
    }

    /// Gives `system` kernel `M`, one of those the scene's kernel type offers: a scene
    /// `Scene<T, D, Mixed<WendlandC2, CubicSpline>>` has Wendland C2 for every system and
    /// the cubic spline for those given it.
    pub fn set_kernel<M: Kernel, S>(&mut self, system: Handle<S>) -> Result<()> {
        let Some(member) = K::member_index(std::any::TypeId::of::<M>()) else {
            return input(format!(
                "system `{}` cannot have the kernel {}: the scene's kernels are {} \
                 (Scene<T, D, {}>); build it as Scene<T, D, Mixed<{}, {}>> to offer it too",
                self.slots[system.index].name,
                M::NAME,
                self.kernel_names().join(", "),
                short_type_name::<K>(),
                short_type_name::<K>(),
                short_type_name::<M>()
            ));
        };
        self.change_smoothing(system.index, |s| s.kernel = member)
    }

    /// Changes system `index`'s smoothing length or kernel, and the periodic cells with
    /// them; where the box is then too small for the support, nothing changes.
    fn change_smoothing(
        &mut self,
        index: usize,
        change: impl FnOnce(&mut Slot<T, D>),
    ) -> Result<()> {
        let before = (self.slots[index].h, self.slots[index].kernel);
        change(&mut self.slots[index]);
        if let Err(e) = self.make_periodic() {
            (self.slots[index].h, self.slots[index].kernel) = before;
            return Err(e);
        }
        self.prepared = false;
        Ok(())
    }

    /// The names of the kernels the scene offers its systems, the scene's own first.
    pub fn kernel_names(&self) -> Vec<&'static str> {
        (0..K::members())
            .map(|m| KernelNumbers::of::<K, T>(m, 1.0, D).name)
            .collect()
    }

    /// The smoothing length of system `index`.
    pub fn smoothing_length(&self, index: usize) -> f64 {
        self.slots[index].h
    }

    /// The kernel of system `index`, at its smoothing length.
    pub fn kernel_of(&self, index: usize) -> KernelNumbers {
        let s = &self.slots[index];
        KernelNumbers::of::<K, T>(s.kernel, s.h, D)
    }

    /// The kernel of a pass of system `a` over system `b`: the kernel and smoothing length
    /// of the one with the larger support.
    pub fn pair_kernel(&self, a: usize, b: usize) -> KernelNumbers {
        pair_kernel::<K, T, D>(&self.slots, a, b)
    }

    /// The largest support radius of the scene's kernels at their systems' smoothing
    /// lengths (the scene's own kernel and h included).
    fn largest_support(&self) -> f64 {
        let own = KernelNumbers::of::<K, T>(0, self.kernel.h.f64(), D).radius;
        self.slots
            .iter()
            .map(|s| KernelNumbers::of::<K, T>(s.kernel, s.h, D).radius)
            .fold(own, f64::max)
    }

    /// The periodic axes from the box `set_periodic` was given, in cells at least the
    /// largest support wide, on every system's grid.
    pub(crate) fn make_periodic(&mut self) -> Result<()> {
        let Some((lo, hi, axes)) = &self.periodic_box else {
            return Ok(());
        };
        let p = Periodic::new(lo, hi, axes, self.largest_support())?;
        for s in &mut self.slots {
            s.grid.set_periodic(p.clone());
            s.grid_built = false;
        }
        self.periodic = Some(p).filter(|p| !p.is_empty());
        self.prepared = false;
        Ok(())
    }

    /// Sizes the grid of every searched system to the largest support of the passes that
    /// search it (`Scene::prepare`), so one cell around a particle holds all it sees.
    pub(crate) fn size_grids(&mut self) {
        let mut radius: Vec<Option<T>> = vec![None; self.slots.len()];
        for p in self.setup_passes.iter().chain(&self.passes) {
            let u = p.usage();
            let Some(b) = u.b.filter(|_| u.is_pair && !u.initial) else {
                continue;
            };
            let r = pair_kernel::<K, T, D>(&self.slots, u.a, b).radius_in::<T>();
            radius[b] = Some(radius[b].map_or(r, |q: T| if r > q { r } else { q }));
        }
        for (s, r) in self.slots.iter_mut().zip(radius) {
            let Some(r) = r.filter(|&r| r != s.grid.radius()) else {
                continue;
            };
            s.grid = CellGrid::new(r);
            if let Some(p) = &self.periodic {
                s.grid.set_periodic(p.clone());
            }
            s.grid_built = false;
        }
    }
}

/// A type's name without its module paths (`Mixed<WendlandC2, CubicSpline>`), as a user
/// writes it.
fn short_type_name<X>() -> String {
    let (mut out, mut ident) = (String::new(), String::new());
    let mut chars = std::any::type_name::<X>().chars().peekable();
    while let Some(c) = chars.next() {
        if c.is_alphanumeric() || c == '_' {
            ident.push(c);
        } else if c == ':' && chars.peek() == Some(&':') {
            chars.next();
            ident.clear();
        } else {
            out.push_str(&ident);
            ident.clear();
            out.push(c);
        }
    }
    out + &ident
}
