//! `#[sph::pair]`, `#[sph::update]`, `#[sph::step_limit]` and `#[sph::function]`:
//! formulas as terms.

use crate::formula::{kind_of, rust_type, wgsl_type, Context, Kind, Names, Translator};
use proc_macro2::TokenStream;
use quote::{format_ident, quote, quote_spanned};
use syn::{spanned::Spanned, FnArg, ItemFn, Pat, Type};

fn camel(name: &str) -> String {
    name.split('_')
        .filter(|s| !s.is_empty())
        .map(|s| {
            let mut c = s.chars();
            c.next()
                .map(|f| f.to_uppercase().chain(c).collect::<String>())
                .unwrap_or_default()
        })
        .collect()
}

fn arg(f: &FnArg) -> syn::Result<(String, &Type)> {
    match f {
        FnArg::Typed(t) => match &*t.pat {
            Pat::Ident(p) => Ok((p.ident.to_string(), &t.ty)),
            other => Err(syn::Error::new(other.span(), "parameters are plain names")),
        },
        FnArg::Receiver(r) => Err(syn::Error::new(r.span(), "a formula takes no `self`")),
    }
}

/// `&mut Sys`, `&Sys` or `&(SysA, SysB)`: the system types, each with `<T, D>` appended.
fn system_types(ty: &Type, mutable: bool, what: &str) -> syn::Result<Vec<TokenStream>> {
    let Type::Reference(r) = ty else {
        let m = if mutable { "&mut " } else { "&" };
        return Err(syn::Error::new(
            ty.span(),
            format!("{what} is passed by reference: `{m}SystemType`"),
        ));
    };
    if r.mutability.is_some() != mutable {
        let m = if mutable { "&mut " } else { "&" };
        return Err(syn::Error::new(
            ty.span(),
            format!("{what} is `{m}SystemType`"),
        ));
    }
    let elems: Vec<&Type> = match &*r.elem {
        Type::Tuple(t) => t.elems.iter().collect(),
        other => vec![other],
    };
    elems
        .into_iter()
        .map(|t| match t {
            Type::Path(p) if p.qself.is_none() => {
                let mut p = p.path.clone();
                let last = p.segments.last_mut().unwrap();
                if !last.arguments.is_empty() {
                    return Err(syn::Error::new(
                        last.arguments.span(),
                        "write the system type without generics",
                    ));
                }
                last.arguments = syn::PathArguments::AngleBracketed(syn::parse_quote!(<T, D>));
                Ok(quote!(#p))
            }
            other => Err(syn::Error::new(
                other.span(),
                "expected a particle system type",
            )),
        })
        .collect()
}

fn str_list(set: &std::collections::BTreeSet<String>) -> TokenStream {
    let items = set.iter();
    quote! { &[#(#items),*] }
}

fn function_deps(set: &std::collections::BTreeSet<String>) -> TokenStream {
    let idents = set.iter().map(|n| format_ident!("{}", n));
    quote! { #( <#idents as ::sph::WgslFunction>::collect(out); )* }
}

fn check_plain(f: &ItemFn) -> syn::Result<()> {
    let sig = &f.sig;
    if !sig.generics.params.is_empty() {
        return Err(syn::Error::new(
            sig.generics.span(),
            "a formula takes no generics",
        ));
    }
    if let Some(a) = &sig.asyncness {
        return Err(syn::Error::new(a.span(), "a formula cannot be async"));
    }
    if let Some(u) = &sig.unsafety {
        return Err(syn::Error::new(u.span(), "a formula cannot be unsafe"));
    }
    Ok(())
}

/// The type a term is named by: its function's name in camel case (`continuity` gives
/// `Continuity`), at the function's name.
fn term_name(f: &ItemFn) -> syn::Ident {
    format_ident!(
        "{}",
        camel(&f.sig.ident.to_string()),
        span = f.sig.ident.span()
    )
}

/// The term's type, with the function's docs and visibility, and its trait impls.
fn term_item(
    f: &ItemFn,
    name: &syn::Ident,
    impls: impl Iterator<Item = TokenStream>,
) -> TokenStream {
    let vis = &f.vis;
    let docs = f.attrs.iter().filter(|a| a.path().is_ident("doc"));
    quote! {
        #(#docs)*
        #[derive(Clone, Copy, Debug, Default)]
        #vis struct #name;
        #(#impls)*
    }
}

pub fn pair(f: ItemFn) -> syn::Result<TokenStream> {
    check_plain(&f)?;
    let args: Vec<&FnArg> = f.sig.inputs.iter().collect();
    if args.len() != 3 {
        return Err(syn::Error::new(
            f.sig.inputs.span(),
            "a pair interaction is `fn name(a: &mut SystemA, b: &SystemB, k: &Pair)`",
        ));
    }
    let (an, at) = arg(args[0])?;
    let (bn, bt) = arg(args[1])?;
    let (kn, kt) = arg(args[2])?;
    let initial = pair_kind(kt)?;
    // Several `a` types (`&mut (FluidA, FluidB)`) share the formula: one impl per pair of types.
    let a_types = system_types(at, true, "the particle `a`")?;
    let b_types = system_types(bt, false, "the neighbour `b`")?;
    let names = Names {
        a: Some(an),
        b: Some(bn),
        k: Some(kn),
    };
    let mut tr = Translator::new(Context::Pair, names, &[]);
    let mut wgsl_body = String::new();
    let body = tr.block(&f.block, &mut wgsl_body)?;
    let fname = f.sig.ident.to_string();
    let wgsl = format!(
        "fn pair_{fname}(i: u32, j: u32, k: Pair, acc: ptr<function, AccA>) {{\n{wgsl_body}}}\n"
    );
    let u = &tr.usage;
    let (reads_a, reads_b, writes) = (
        str_list(&u.reads_a),
        str_list(&u.reads_b),
        str_list(&u.writes_a),
    );
    let uses_w = u.pair.contains("w");
    let uses_dw = u.pair.contains("dw") || u.pair.contains("grad_w");
    let deps = function_deps(&u.functions);
    let sname = term_name(&f);
    let combos = a_types
        .iter()
        .flat_map(|a| b_types.iter().map(move |b| (a, b)));
    let impls = combos.map(|(a_ty, b_ty)| {
        quote! {
            impl<T: ::sph::Real, const D: usize> ::sph::PairTerm<T, D, #a_ty, #b_ty> for #sname {
                const NAME: &'static str = #fname;
                const READS_A: &'static [&'static str] = #reads_a;
                const READS_B: &'static [&'static str] = #reads_b;
                const WRITES: &'static [&'static str] = #writes;
                const USES_W: bool = #uses_w;
                const USES_DW: bool = #uses_dw;
                const INITIAL: bool = #initial;
                const WGSL: &'static str = #wgsl;
                fn wgsl_functions(out: &mut ::std::vec::Vec<&'static str>) { #deps }
                #[inline(always)]
                #[allow(unused_variables, unused_mut, unused_parens, clippy::all)]
                unsafe fn eval(
                    __a: &<#a_ty as ::sph::ParticleSystem<T, D>>::Ptrs,
                    __i: usize,
                    __b: &<#b_ty as ::sph::ParticleSystem<T, D>>::Ptrs,
                    __j: usize,
                    __k: &::sph::Pair<T, D>,
                    __acc: &mut <#a_ty as ::sph::ParticleSystem<T, D>>::Acc,
                ) {
                    #body
                }
            }
        }
    });
    // Both sides of an initial-configuration term need reference positions: checked here,
    // at the user's `k` type, rather than where a scene names the term.
    let reference_check = if initial {
        let span = kt.span();
        let checks = a_types
            .iter()
            .chain(&b_types)
            .map(|t| quote_spanned!(span=> __needs_reference::<#t>();));
        quote_spanned! {span=>
            const _: () = {
                fn __needs_reference<S: ::sph::HasReference>() {}
                #[allow(dead_code)]
                fn __check<T: ::sph::Real, const D: usize>() { #(#checks)* }
            };
        }
    } else {
        quote!()
    };
    let item = term_item(&f, &sname, impls);
    Ok(quote! {
        #item
        #reference_check
    })
}

/// `&Pair` (current configuration) or `&InitialPair` (reference configuration).
fn pair_kind(ty: &Type) -> syn::Result<bool> {
    let name = match ty {
        Type::Reference(r) if r.mutability.is_none() => match &*r.elem {
            Type::Path(p) => p.path.segments.last().map(|s| s.ident.to_string()),
            _ => None,
        },
        _ => None,
    };
    match name.as_deref() {
        Some("Pair") => Ok(false),
        Some("InitialPair") => Ok(true),
        _ => Err(syn::Error::new(
            ty.span(),
            "the pair geometry is `k: &Pair` (current positions) or `k: &InitialPair` (reference positions)",
        )),
    }
}

pub fn update(f: ItemFn) -> syn::Result<TokenStream> {
    check_plain(&f)?;
    let args: Vec<&FnArg> = f.sig.inputs.iter().collect();
    if args.len() != 1 {
        return Err(syn::Error::new(
            f.sig.inputs.span(),
            "an update is `fn name(a: &mut System)`",
        ));
    }
    let (an, at) = arg(args[0])?;
    let a_types = system_types(at, true, "the particle `a`")?;
    let names = Names {
        a: Some(an),
        b: None,
        k: None,
    };
    let mut tr = Translator::new(Context::Update, names, &[]);
    let mut wgsl_body = String::new();
    let body = tr.block(&f.block, &mut wgsl_body)?;
    let fname = f.sig.ident.to_string();
    let wgsl = format!("fn update_{fname}(i: u32) {{\n{wgsl_body}}}\n");
    let u = &tr.usage;
    let (reads, writes) = (str_list(&u.reads_a), str_list(&u.writes_a));
    let deps = function_deps(&u.functions);
    let sname = term_name(&f);
    let impls = a_types.iter().map(|a_ty| {
        quote! {
            impl<T: ::sph::Real, const D: usize> ::sph::UpdateTerm<T, D, #a_ty> for #sname {
                const NAME: &'static str = #fname;
                const READS: &'static [&'static str] = #reads;
                const WRITES: &'static [&'static str] = #writes;
                const WGSL: &'static str = #wgsl;
                fn wgsl_functions(out: &mut ::std::vec::Vec<&'static str>) { #deps }
                #[inline(always)]
                #[allow(unused_variables, unused_mut, unused_parens, clippy::all)]
                unsafe fn eval(__a: &<#a_ty as ::sph::ParticleSystem<T, D>>::Ptrs, __i: usize) {
                    #body
                }
            }
        }
    });
    Ok(term_item(&f, &sname, impls))
}

/// `fn name(a: &System, k: &Step) -> Real`: a bound on the step size at one particle; the
/// runtime takes the least over the system's particles, on both backends.
pub fn step_limit(f: ItemFn) -> syn::Result<TokenStream> {
    check_plain(&f)?;
    let args: Vec<&FnArg> = f.sig.inputs.iter().collect();
    let shape = "a step limit is `fn name(a: &System, k: &Step) -> Real`";
    if args.len() != 2 {
        return Err(syn::Error::new(f.sig.inputs.span(), shape));
    }
    let (an, at) = arg(args[0])?;
    let (kn, kt) = arg(args[1])?;
    let a_types = system_types(at, false, "the particle `a` of a step limit")?;
    let is_step = matches!(kt, Type::Reference(r) if r.mutability.is_none()
        && matches!(&*r.elem, Type::Path(p) if p.path.segments.last().is_some_and(|s| s.ident == "Step")));
    if !is_step {
        return Err(syn::Error::new(
            kt.span(),
            "the step is `k: &Step` (its `h` and `cfl`)",
        ));
    }
    match &f.sig.output {
        syn::ReturnType::Type(_, ret) if kind_of(ret)? == Kind::Real => {}
        other => {
            return Err(syn::Error::new(
                other.span(),
                "a step limit returns the bound as a `Real`: `-> Real`",
            ))
        }
    }
    let names = Names {
        a: Some(an),
        b: None,
        k: Some(kn),
    };
    let mut tr = Translator::new(Context::StepLimit, names, &[]);
    let mut wgsl_body = String::new();
    let body = tr.block(&f.block, &mut wgsl_body)?;
    if !wgsl_body.contains("return ") {
        return Err(syn::Error::new(
            f.block.span(),
            "a step limit ends with the bound it gives (an expression without `;`)",
        ));
    }
    let fname = f.sig.ident.to_string();
    let wgsl = format!("fn step_limit_{fname}(i: u32, k: Step) -> Real {{\n{wgsl_body}}}\n");
    let reads = str_list(&tr.usage.reads_a);
    let deps = function_deps(&tr.usage.functions);
    let sname = term_name(&f);
    let impls = a_types.iter().map(|a_ty| {
        quote! {
            impl<T: ::sph::Real, const D: usize> ::sph::StepLimitTerm<T, D, #a_ty> for #sname {
                const NAME: &'static str = #fname;
                const READS: &'static [&'static str] = #reads;
                const WGSL: &'static str = #wgsl;
                fn wgsl_functions(out: &mut ::std::vec::Vec<&'static str>) { #deps }
                #[inline(always)]
                #[allow(unused_variables, unused_parens, clippy::all)]
                unsafe fn eval(
                    __a: &<#a_ty as ::sph::ParticleSystem<T, D>>::Ptrs,
                    __i: usize,
                    __k: &::sph::Step<T>,
                ) -> T {
                    #body
                }
            }
        }
    });
    Ok(term_item(&f, &sname, impls))
}

pub fn function(f: ItemFn) -> syn::Result<TokenStream> {
    check_plain(&f)?;
    let mut params = Vec::new();
    let mut kinds = Vec::new();
    for a in &f.sig.inputs {
        let (n, t) = arg(a)?;
        kinds.push(kind_of(t)?);
        params.push(n);
    }
    let syn::ReturnType::Type(_, ret) = &f.sig.output else {
        return Err(syn::Error::new(
            f.sig.span(),
            "a DSL function returns a `Real`, `Vector` or `Matrix`",
        ));
    };
    let ret_kind = kind_of(ret)?;
    let names = Names {
        a: None,
        b: None,
        k: None,
    };
    let mut tr = Translator::new(Context::Function, names, &params);
    let mut wgsl_body = String::new();
    let body = tr.block(&f.block, &mut wgsl_body)?;
    if !wgsl_body.contains("return ") {
        return Err(syn::Error::new(
            f.block.span(),
            "a DSL function ends with the expression it returns",
        ));
    }
    let fname = &f.sig.ident;
    let wgsl_params = params
        .iter()
        .zip(&kinds)
        .map(|(p, k)| format!("l_{p}: {}", wgsl_type(*k)))
        .collect::<Vec<_>>()
        .join(", ");
    let wgsl = format!(
        "fn {fname}({wgsl_params}) -> {} {{\n{wgsl_body}}}\n",
        wgsl_type(ret_kind)
    );
    let uses_dim = kinds
        .iter()
        .chain(std::iter::once(&ret_kind))
        .any(|k| *k != Kind::Real);
    let generics = if uses_dim {
        quote!(<T: ::sph::Real, const D: usize>)
    } else {
        quote!(<T: ::sph::Real>)
    };
    let rust_params = params.iter().zip(&kinds).map(|(p, k)| {
        let id = format_ident!("{}", p);
        let t = rust_type(*k, proc_macro2::Span::call_site());
        quote!(#id: #t)
    });
    let rt = rust_type(ret_kind, ret.span());
    let deps = function_deps(&tr.usage.functions);
    let vis = &f.vis;
    let attrs = &f.attrs;
    Ok(quote! {
        #(#attrs)*
        #[inline(always)]
        #[allow(unused_parens, clippy::all)]
        #vis fn #fname #generics (#(#rust_params),*) -> #rt { #body }

        #[doc(hidden)]
        #[allow(non_camel_case_types)]
        #vis struct #fname {}
        impl ::sph::WgslFunction for #fname {
            const WGSL: &'static str = #wgsl;
            fn collect(out: &mut ::std::vec::Vec<&'static str>) {
                #deps
                if !out.contains(&Self::WGSL) { out.push(Self::WGSL); }
            }
        }
    })
}
