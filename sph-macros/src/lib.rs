//! The `sph` DSL. Four attribute macros turn ordinary-looking Rust items into particle
//! systems and the terms that act on them; each formula is translated once into Rust (for
//! the CPU executor) and once into WGSL (for the GPU executor), from the same syntax tree.
//!
//! - `#[sph::system]` on a struct: per-particle fields by role, struct-of-arrays storage.
//! - `#[sph::pair]` on `fn f(a: &mut A, b: &B, k: &Pair)`: a pairwise interaction that
//!   accumulates into `a` (gather; `b` is read only).
//! - `#[sph::update]` on `fn f(a: &mut A)`: a per-particle update.
//! - `#[sph::function]` on `fn f(x: Real, ...) -> Real`: a function formulas may call.

mod formula;
mod system;
mod terms;

use proc_macro::TokenStream;

fn finish(r: syn::Result<proc_macro2::TokenStream>) -> TokenStream {
    r.unwrap_or_else(|e| e.to_compile_error()).into()
}

fn no_args(attr: TokenStream, what: &str) -> syn::Result<()> {
    if attr.is_empty() {
        Ok(())
    } else {
        Err(syn::Error::new(
            proc_macro2::TokenStream::from(attr)
                .into_iter()
                .next()
                .unwrap()
                .span(),
            format!("#[sph::{what}] takes no arguments"),
        ))
    }
}

/// Declares a particle system. Fields carry one role each:
/// `#[position]` (the coordinates, integrated with the velocity), `#[velocity]`,
/// `#[state]` (integrated: the macro adds `d_<name>`), `#[aux]` (recomputed every
/// right-hand side), `#[constant]` (per particle) and `#[param]` (one per system).
#[proc_macro_attribute]
pub fn system(attr: TokenStream, item: TokenStream) -> TokenStream {
    finish(no_args(attr, "system").and_then(|_| system::expand(syn::parse(item)?)))
}

/// Declares a pairwise interaction between particle `a` and neighbour `b`.
#[proc_macro_attribute]
pub fn pair(attr: TokenStream, item: TokenStream) -> TokenStream {
    finish(no_args(attr, "pair").and_then(|_| terms::pair(syn::parse(item)?)))
}

/// Declares a per-particle update (equation of state, body forces, boundary values).
#[proc_macro_attribute]
pub fn update(attr: TokenStream, item: TokenStream) -> TokenStream {
    finish(no_args(attr, "update").and_then(|_| terms::update(syn::parse(item)?)))
}

/// Declares a function of reals, vectors and matrices that formulas may call.
#[proc_macro_attribute]
pub fn function(attr: TokenStream, item: TokenStream) -> TokenStream {
    finish(no_args(attr, "function").and_then(|_| terms::function(syn::parse(item)?)))
}
