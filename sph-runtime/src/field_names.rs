//! Fields by name, so that a term serves every system that has the fields it reads.
//!
//! `#[sph::system]` implements these traits for each of its fields, keyed by the field's
//! name spelt as a type (`rho` is `(Ch<'r'>, Ch<'h'>, Ch<'o'>)`), and the terms read and
//! write through them. A built-in term (`PressureGradient`, `AdamiPressureSums`, ...) thus
//! applies to a user's own system whose fields have the names and kinds it reads; the
//! systems a term lists only fix those kinds and are checked where the term is declared.

/// One character of a field's name: a field's name as a type is the tuple of its characters.
pub struct Ch<const C: char>;

/// Reading field `N` at a particle.
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no field `{N}` (the name one character at a time), which the formula reads",
    label = "read here",
    note = "a term reads fields by name: give the system a field of that name and kind, or write the term for it"
)]
pub trait Field<N> {
    type Value: Copy;
    /// # Safety
    /// `i` is in range and the field is allocated.
    unsafe fn get(&self, i: usize) -> Self::Value;
}

/// Writing field `N` at a particle, in an update. The place of a field that is given once
/// or a parameter is a wrapper that formulas cannot store into.
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no field `{N}` (the name one character at a time), which the formula writes",
    label = "written here",
    note = "a term writes fields by name: give the system a field of that name and kind, or write the term for it"
)]
pub trait FieldPlace<N> {
    type Place;
    /// # Safety
    /// `i` is in range, the field is allocated and no other thread touches particle `i`.
    #[allow(clippy::mut_from_ref)]
    unsafe fn place(&self, i: usize) -> &mut Self::Place;
}

/// The sum a particle accumulates for field `N` over its neighbours, in a pair pass.
#[diagnostic::on_unimplemented(
    message = "`{Self}` accumulates no field `{N}` (the name one character at a time), which the pair term adds to",
    label = "accumulated here",
    note = "a pair term accumulates into #[aux] fields and the derivatives `d_` of #[velocity] and #[state] fields"
)]
pub trait Accumulates<N> {
    type Value;
    fn slot(&mut self) -> &mut Self::Value;
}

#[diagnostic::on_unimplemented(
    message = "`{Self}` keeps no per-contact field `{N}` (the name one character at a time), which the pair term reads as `a.name[b]`",
    label = "read here",
    note = "declare the field `#[contact(slots = S)]` in the system"
)]
/// A per-contact field (`#[contact(slots = S)]`), read in a pair term as `a.xi[b]`: the
/// value particle `i` keeps for the contact whose key (the neighbour's `id` + 1) is
/// `key`, or zero where it keeps none (a new contact starts from zero).
pub trait ContactState<N, T> {
    type Value;
    /// # Safety
    /// `i` is a particle of the view's system.
    unsafe fn contact(&self, i: usize, key: T) -> Self::Value;
}

#[diagnostic::on_unimplemented(
    message = "`{Self}` accumulates no per-contact rate `{N}` (the name one character at a time), which the pair term adds to as `a.d_name[b]`",
    label = "accumulated here",
    note = "the rates `d_xi` are those of a `#[contact(slots = S)] xi` field"
)]
/// The rate of a per-contact field, accumulated in a pair term as `a.d_xi[b] += ...`:
/// summed per contact key. Storing the sums (`ParticleSystem::acc_add`) keeps each
/// contact in its slot, releases the slots of contacts no pair named and gives each new
/// contact a free slot, from zero.
pub trait ContactAccumulates<N, T> {
    type Value;
    fn add(&mut self, key: T, value: Self::Value);
}
