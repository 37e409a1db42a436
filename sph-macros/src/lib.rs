//! The `sph` DSL. Five attribute macros turn ordinary-looking Rust items into particle
//! systems and the terms that act on them; each formula is translated once into Rust (for
//! the CPU executor) and once into WGSL (for the GPU executor), from the same syntax tree.
//!
//! - `#[sph::system]` on a struct: per-particle fields by role, struct-of-arrays storage.
//! - `#[sph::pair]` on `fn f(a: &mut A, b: &B, k: &Pair)`: a pairwise interaction that
//!   accumulates into `a` (gather; `b` is read only).
//! - `#[sph::update]` on `fn f(a: &mut A)`: a per-particle update.
//! - `#[sph::step_limit]` on `fn f(a: &A, k: &Step) -> Real`: a bound on the step size at
//!   one particle (the scene takes the least).
//! - `#[sph::function]` on `fn f(x: Real, ...) -> Real`: a function formulas may call.
//!
//! Each takes one optional argument, `debug` (`#[sph::pair(debug)]`): the compiler then
//! prints the Rust and the WGSL generated for that declaration.

mod formula;
/// The maths library's table, shared with the runtime (which makes the WGSL prelude from it).
#[allow(dead_code)]
#[path = "../../sph-runtime/src/maths.rs"]
mod maths;
mod system;
mod terms;

use proc_macro::TokenStream;

fn finish(r: syn::Result<proc_macro2::TokenStream>) -> TokenStream {
    r.unwrap_or_else(|e| e.to_compile_error()).into()
}

/// The one argument a DSL attribute takes: `debug`, which prints the generated Rust and
/// WGSL of the declaration while it compiles (as CubeCL's `#[cube(debug)]`).
fn debug_arg(attr: TokenStream, what: &str) -> syn::Result<bool> {
    let attr = proc_macro2::TokenStream::from(attr);
    let Some(first) = attr.clone().into_iter().next() else {
        return Ok(false);
    };
    if attr.to_string() == "debug" {
        return Ok(true);
    }
    Err(syn::Error::new(
        first.span(),
        format!(
            "#[sph::{what}] takes no arguments but `debug`, which prints the generated Rust and WGSL"
        ),
    ))
}

/// Expands with `expand`, and prints what it made where `debug` asks for it.
fn run(
    attr: TokenStream,
    what: &str,
    expand: impl FnOnce() -> syn::Result<proc_macro2::TokenStream>,
) -> TokenStream {
    let result = debug_arg(attr, what).and_then(|debug| {
        let out = expand()?;
        if debug {
            show(what, &out);
        }
        Ok(out)
    });
    finish(result)
}

fn show(what: &str, out: &proc_macro2::TokenStream) {
    eprintln!("==== #[sph::{what}(debug)]: the generated Rust ====\n{out}\n");
    let mut wgsl = Vec::new();
    wgsl_strings(out.clone(), &mut wgsl);
    for w in wgsl {
        eprintln!("==== #[sph::{what}(debug)]: the generated WGSL ====\n{w}");
    }
}

/// The WGSL sources among a token stream's string literals.
fn wgsl_strings(tokens: proc_macro2::TokenStream, out: &mut Vec<String>) {
    for t in tokens {
        match t {
            proc_macro2::TokenTree::Group(g) => wgsl_strings(g.stream(), out),
            proc_macro2::TokenTree::Literal(l) => {
                if let Ok(s) = syn::parse_str::<syn::LitStr>(&l.to_string()) {
                    if s.value().starts_with("fn ") {
                        out.push(s.value());
                    }
                }
            }
            _ => {}
        }
    }
}

/// Declares a particle system. Fields carry one role each:
/// `#[position]` (the coordinates, integrated with the velocity), `#[velocity]`,
/// `#[state]` (integrated: the macro adds `d_<name>`), `#[aux]` (recomputed every
/// right-hand side), `#[constant]` (per particle) and `#[param]` (one per system).
#[proc_macro_attribute]
pub fn system(attr: TokenStream, item: TokenStream) -> TokenStream {
    run(attr, "system", || system::expand(syn::parse(item)?))
}

/// Declares fields once, for systems to include with `#[include] name: Group`.
#[proc_macro_attribute]
pub fn field_group(attr: TokenStream, item: TokenStream) -> TokenStream {
    run(attr, "field_group", || {
        system::field_group(syn::parse(item)?)
    })
}

/// Declares a pairwise interaction between particle `a` and neighbour `b`.
#[proc_macro_attribute]
pub fn pair(attr: TokenStream, item: TokenStream) -> TokenStream {
    run(attr, "pair", || terms::pair(syn::parse(item)?))
}

/// Declares a per-particle update (equation of state, body forces, boundary values).
#[proc_macro_attribute]
pub fn update(attr: TokenStream, item: TokenStream) -> TokenStream {
    run(attr, "update", || terms::update(syn::parse(item)?))
}

/// Declares a bound on the step size at one particle, `fn name(a: &System, k: &Step) ->
/// Real` (`k.h`, `k.cfl`); a scene takes the least over the particles of every system it
/// names the limit for (`Scene::step_limit`).
#[proc_macro_attribute]
pub fn step_limit(attr: TokenStream, item: TokenStream) -> TokenStream {
    run(attr, "step_limit", || terms::step_limit(syn::parse(item)?))
}

/// Declares a function of reals, vectors and matrices that formulas may call.
/// `#[sph::function]`, `#[sph::function(debug)]`, or `#[sph::function(law = Family)]` for
/// a function that is a law of a family declared with `sph::law!`.
#[proc_macro_attribute]
pub fn function(attr: TokenStream, item: TokenStream) -> TokenStream {
    let parsed = syn::parse::Parser::parse(
        |input: syn::parse::ParseStream| -> syn::Result<Option<syn::Path>> {
            if input.peek(syn::Ident) && input.fork().parse::<syn::Ident>()? == "law" {
                input.parse::<syn::Ident>()?;
                input.parse::<syn::Token![=]>()?;
                let family = input.parse()?;
                if !input.is_empty() {
                    return Err(input.error("`#[sph::function(law = Family)]` takes one family"));
                }
                Ok(Some(family))
            } else {
                input.parse::<proc_macro2::TokenStream>()?;
                Ok(None)
            }
        },
        attr.clone(),
    );
    match parsed {
        Ok(Some(family)) => finish(syn::parse(item).and_then(|f| terms::function(f, Some(family)))),
        Ok(None) => run(attr, "function", || {
            terms::function(syn::parse(item)?, None)
        }),
        Err(e) => finish(Err(e)),
    }
}

/// `sph::law! { /// docs  pub trait Family(x: Real, ...) -> Real; }`: a family of laws, the
/// functions (`#[sph::function(law = Family)]`) a pair term generic over it may call.
#[proc_macro]
pub fn law(input: TokenStream) -> TokenStream {
    finish(syn::parse(input).and_then(terms::law))
}
