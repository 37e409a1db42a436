//! `#[sph::pair]`, `#[sph::update]`, `#[sph::step_limit]` and `#[sph::function]`:
//! formulas as terms.

use crate::formula::{
    kind_of, law_alias, name_type, rust_type, wgsl_type, Access, Context, Kind, LawParam, Names,
    Reach, Side, Translator,
};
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

/// A system type a term lists: its path as written, which stands for `Path<T, D>` in the
/// generated code.
pub struct SystemType {
    path: syn::Path,
}

impl SystemType {
    /// The type at a given precision and dimension (`Path<f64, 3>`).
    fn at(&self, precision: TokenStream, dim: TokenStream) -> TokenStream {
        let mut p = self.path.clone();
        let last = p.segments.last_mut().unwrap();
        last.arguments = syn::PathArguments::AngleBracketed(syn::parse_quote!(<#precision, #dim>));
        quote!(#p)
    }

    fn name(&self) -> String {
        self.path.segments.last().unwrap().ident.to_string()
    }
}

impl quote::ToTokens for SystemType {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        tokens.extend(self.at(quote!(T), quote!(D)));
    }
}

/// `&mut Sys`, `&Sys` or `&(SysA, SysB)`: the system types.
fn system_types(ty: &Type, mutable: bool, what: &str) -> syn::Result<Vec<SystemType>> {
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
                let last = p.path.segments.last().unwrap();
                if !last.arguments.is_empty() {
                    return Err(syn::Error::new(
                        last.arguments.span(),
                        "write the system type without generics",
                    ));
                }
                Ok(SystemType {
                    path: p.path.clone(),
                })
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
            "a formula takes no generics (a pair term may take laws: `fn name<L: Family>(...)`)",
        ));
    }
    check_signature(f)
}

/// A pair term's laws, `<L: NormalForce, ...>`: type parameters, each bound by one law
/// family of `sph::law!`.
fn law_params(f: &ItemFn) -> syn::Result<Vec<LawParam>> {
    let g = &f.sig.generics;
    if let Some(w) = &g.where_clause {
        return Err(syn::Error::new(
            w.span(),
            "a term's laws are bound in its brackets: `fn name<L: Family>(...)`",
        ));
    }
    let shape = "a pair term's generics are laws, each bound by its family: `<L: NormalForce>`";
    g.params
        .iter()
        .map(|p| match p {
            syn::GenericParam::Type(t) if t.default.is_none() && t.bounds.len() == 1 => {
                match t.bounds.first() {
                    Some(syn::TypeParamBound::Trait(b))
                        if b.lifetimes.is_none()
                            && matches!(b.modifier, syn::TraitBoundModifier::None) =>
                    {
                        Ok(LawParam {
                            ident: t.ident.clone(),
                            family: b.path.clone(),
                        })
                    }
                    _ => Err(syn::Error::new(t.span(), shape)),
                }
            }
            other => Err(syn::Error::new(other.span(), shape)),
        })
        .collect()
}

fn check_signature(f: &ItemFn) -> syn::Result<()> {
    let sig = &f.sig;
    if let Some(a) = &sig.asyncness {
        return Err(syn::Error::new(a.span(), "a formula cannot be async"));
    }
    if let Some(u) = &sig.unsafety {
        return Err(syn::Error::new(u.span(), "a formula cannot be unsafe"));
    }
    Ok(())
}

/// The bounds a term's impl puts on the systems it serves (`__A`, `__B`): each field its
/// body reaches, of the kind the field has in the first system the term lists for that
/// side. So the term serves any system with fields of those names and kinds, and an
/// unknown field is an error at the user's token.
fn field_bounds(
    accesses: &[Access],
    src_a: &SystemType,
    src_b: Option<&SystemType>,
) -> Vec<TokenStream> {
    accesses
        .iter()
        .map(|x| {
            let span = x.span;
            let (sys, src) = match x.side {
                Side::A => (quote!(__A), src_a),
                Side::B => (quote!(__B), src_b.expect("a neighbour in a pair term")),
            };
            let key = name_type(&x.name, span);
            let src = quote!(#src);
            let view = |s: &TokenStream| quote!(<#s as ::sph::ParticleSystem<T, D>>::Ptrs);
            let sums = |s: &TokenStream| quote!(<#s as ::sph::ParticleSystem<T, D>>::Acc);
            let (own, given) = (view(&sys), view(&src));
            let bound = match x.reach {
                Reach::Read => quote! {
                    #own: ::sph::Field<#key, Value = <#given as ::sph::Field<#key>>::Value>,
                },
                Reach::Write => quote! {
                    #own: ::sph::FieldPlace<#key, Place = <#given as ::sph::FieldPlace<#key>>::Place>,
                },
                Reach::Accumulate => {
                    let (own, given) = (sums(&sys), sums(&src));
                    quote! {
                        #own: ::sph::Accumulates<#key, Value = <#given as ::sph::Accumulates<#key>>::Value>,
                    }
                }
                Reach::PairVelocity => quote! { #own: ::sph::dsl::PairVelocity<T, D>, },
                Reach::Contact => quote! {
                    #own: ::sph::ContactState<#key, T, Value = <#given as ::sph::ContactState<#key, T>>::Value>,
                },
                Reach::ContactAccumulate => {
                    let (own, given) = (sums(&sys), sums(&src));
                    quote! {
                        #own: ::sph::ContactAccumulates<#key, T, Value = <#given as ::sph::ContactAccumulates<#key, T>>::Value>,
                    }
                }
            };
            // Every token at the field's: a bound that fails is reported there.
            respan(bound, span)
        })
        .collect()
}

/// `tokens`, every one of them at `span`: so that the compiler reports a bound that fails
/// at the user's token, whatever part of it fails.
fn respan(tokens: TokenStream, span: proc_macro2::Span) -> TokenStream {
    use proc_macro2::{Group, TokenTree};
    tokens
        .into_iter()
        .map(|t| match t {
            TokenTree::Group(g) => {
                let mut inner = Group::new(g.delimiter(), respan(g.stream(), span));
                inner.set_span(span);
                TokenTree::Group(inner)
            }
            mut other => {
                other.set_span(span);
                other
            }
        })
        .collect()
}

/// The checks of the systems a term lists, where it is declared (a scene naming the term
/// for other systems checks those there): `serves` for each listed combination but the
/// first, whose kinds the impl takes; `k.v_ab`'s velocities and an initial-configuration
/// term's reference positions on every listed system, at the user's tokens.
fn declaration_checks(
    accesses: &[Access],
    a_types: &[SystemType],
    b_types: &[SystemType],
    reference: Option<proc_macro2::Span>,
    laws: TokenStream,
    serves: TokenStream,
) -> TokenStream {
    let velocity = accesses
        .iter()
        .filter(|x| x.reach == Reach::PairVelocity)
        .flat_map(|x| {
            let types = if x.side == Side::A { a_types } else { b_types };
            types
                .iter()
                .map(move |t| respan(quote!(__has_velocity::<T, D, #t>();), x.span))
        });
    let systems = a_types
        .iter()
        .chain(b_types)
        .map(|t| quote!(__is_system::<T, D, #t>();));
    let references = reference.into_iter().flat_map(|span| {
        a_types
            .iter()
            .chain(b_types)
            .map(move |t| respan(quote!(__needs_reference::<#t>();), span))
    });
    quote! {
        const _: () = {
            #[allow(dead_code)]
            fn __has_velocity<T: ::sph::Real, const D: usize, S: ::sph::ParticleSystem<T, D>>()
            where
                S::Ptrs: ::sph::dsl::PairVelocity<T, D>,
            {
            }
            #[allow(dead_code)]
            fn __needs_reference<S: ::sph::HasReference>() {}
            #[allow(dead_code)]
            fn __is_system<T: ::sph::Real, const D: usize, S: ::sph::ParticleSystem<T, D>>() {}
            #[allow(dead_code)]
            fn __check<T: ::sph::Real, const D: usize, #laws>() {
                #serves
                #(#systems)*
                #(#velocity)*
                #(#references)*
            }
        };
    }
}

/// What a term lists, reads and writes.
struct TermShape<'a> {
    declaration: &'a str,
    laws: &'a [LawParam],
    a_types: &'a [SystemType],
    b_types: &'a [SystemType],
    reads_a: &'a TokenStream,
    reads_b: &'a TokenStream,
    writes: &'a TokenStream,
}

/// `Term::info()`, for the catalogue of terms (`docs/terms.md`): the fields' kinds and
/// roles are those of the first system of each side.
fn info_fn(f: &ItemFn, sname: &syn::Ident, shape: TermShape) -> TokenStream {
    let name = f.sig.ident.to_string();
    let type_name = sname.to_string();
    // The docs' first paragraph.
    let lines: Vec<String> = f
        .attrs
        .iter()
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) if nv.path.is_ident("doc") => match &nv.value {
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(s.value().trim().to_string()),
                _ => None,
            },
            _ => None,
        })
        .collect();
    let summary = lines
        .iter()
        .take_while(|l| !l.is_empty())
        .cloned()
        .collect::<Vec<_>>()
        .join(" ");
    let names = |types: &[SystemType]| {
        let n = types.iter().map(SystemType::name);
        quote!(&[#(#n),*])
    };
    let fields = |types: &[SystemType]| match types.first() {
        Some(t) => {
            let t = t.at(quote!(f64), quote!(3));
            quote!(<#t as ::sph::ParticleSystem<f64, 3>>::FIELDS)
        }
        None => quote!(&[]),
    };
    let (lists_a, lists_b) = (names(shape.a_types), names(shape.b_types));
    let (fields_a, fields_b) = (fields(shape.a_types), fields(shape.b_types));
    let families = shape.laws.iter().map(|l| {
        let fam = &l.family;
        quote!(#fam).to_string().replace(' ', "")
    });
    let idents: Vec<&syn::Ident> = shape.laws.iter().map(|l| &l.ident).collect();
    let (declaration, reads_a, reads_b, writes) = (
        shape.declaration,
        shape.reads_a,
        shape.reads_b,
        shape.writes,
    );
    quote! {
        impl<#(#idents),*> #sname<#(#idents),*> {
            /// What the term lists, reads and writes (the catalogue of terms).
            pub fn info() -> ::sph::TermInfo {
                ::sph::TermInfo {
                    name: #name,
                    type_name: #type_name,
                    declaration: #declaration,
                    laws: &[#(#families),*],
                    lists_a: #lists_a,
                    lists_b: #lists_b,
                    fields_a: #fields_a,
                    fields_b: #fields_b,
                    reads_a: #reads_a,
                    reads_b: #reads_b,
                    writes: #writes,
                    summary: #summary,
                }
            }
        }
    }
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

/// The term's type, with the function's docs and visibility, its trait impl and the
/// checks of the systems it lists. A term generic over laws is `Name<L, ...>`, made with
/// `Name::new()` (or `default()`).
fn term_item(
    f: &ItemFn,
    name: &syn::Ident,
    laws: &[&syn::Ident],
    imp: TokenStream,
    checks: TokenStream,
) -> TokenStream {
    let vis = &f.vis;
    let docs = f.attrs.iter().filter(|a| a.path().is_ident("doc"));
    let ty = if laws.is_empty() {
        quote! {
            #[derive(Clone, Copy, Debug, Default)]
            #vis struct #name;
        }
    } else {
        let text = name.to_string();
        quote! {
            #vis struct #name<#(#laws),*>(::core::marker::PhantomData<fn() -> (#(#laws,)*)>);
            impl<#(#laws),*> #name<#(#laws),*> {
                pub const fn new() -> Self {
                    Self(::core::marker::PhantomData)
                }
            }
            impl<#(#laws),*> ::core::clone::Clone for #name<#(#laws),*> {
                fn clone(&self) -> Self {
                    *self
                }
            }
            impl<#(#laws),*> ::core::marker::Copy for #name<#(#laws),*> {}
            impl<#(#laws),*> ::core::default::Default for #name<#(#laws),*> {
                fn default() -> Self {
                    Self::new()
                }
            }
            impl<#(#laws),*> ::core::fmt::Debug for #name<#(#laws),*> {
                fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                    f.write_str(#text)
                }
            }
        }
    };
    quote! {
        #(#docs)*
        #ty
        #imp
        #checks
    }
}

/// `__serves`, which holds where the term serves the systems `systems` (each a list of
/// type arguments for the term's trait `bound`, of parameters `params`), and its calls.
fn serves(
    term: &TokenStream,
    params: TokenStream,
    bound: TokenStream,
    systems: impl Iterator<Item = TokenStream>,
    span: proc_macro2::Span,
) -> TokenStream {
    let calls = systems.map(|s| respan(quote!(__serves::<T, D, #s, #term>();), span));
    quote! {
        fn __serves<T: ::sph::Real, const D: usize, #params, P>()
        where
            P: #bound,
        {
        }
        #(#calls)*
    }
}

pub fn pair(f: ItemFn) -> syn::Result<TokenStream> {
    check_signature(&f)?;
    let laws = law_params(&f)?;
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
    let (initial, at_field) = pair_kind(kt)?;
    // Several `a` types (`&mut (FluidA, FluidB)`) share the formula; the first of each side
    // gives the fields' kinds, and the term serves any system with fields of those kinds.
    let a_types = system_types(at, true, "the particle `a`")?;
    let b_types = system_types(bt, false, "the neighbour `b`")?;
    let names = Names {
        a: Some(an),
        b: Some(bn),
        k: Some(kn),
    };
    let mut tr = Translator::new(Context::Pair, names, &[]).with_laws(laws.clone());
    let mut wgsl_body = String::new();
    let body = tr.block(&f.block, &mut wgsl_body)?;
    // The point the geometry is taken at is a field the term reads.
    if let Some(at) = &at_field {
        let name = at.to_string();
        tr.usage.reads_a.insert(name.clone());
        tr.usage.reach(Side::A, Reach::Read, &name, at.span());
    }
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
    // A term generic over laws is `Name<L, ...>`, and its WGSL calls each law's alias.
    let law_names: Vec<&syn::Ident> = laws.iter().map(|l| &l.ident).collect();
    let law_bounds: Vec<TokenStream> = laws
        .iter()
        .map(|l| {
            let (i, fam) = (&l.ident, &l.family);
            quote!(#i: #fam)
        })
        .collect();
    let term_ty = if laws.is_empty() {
        quote!(#sname)
    } else {
        quote!(#sname<#(#law_names),*>)
    };
    let bounds = field_bounds(&u.accesses, &a_types[0], Some(&b_types[0]));
    // Both sides of an initial-configuration term need reference positions.
    let needs_reference =
        initial.then(|| quote!(__A: ::sph::HasReference, __B: ::sph::HasReference,));
    // The point of `PairAt<field>` is a vector.
    let at_vector = at_field.as_ref().map(|at| {
        let key = name_type(&at.to_string(), at.span());
        quote_spanned! {at.span()=>
            <<__A as ::sph::ParticleSystem<T, D>>::Ptrs as ::sph::Field<#key>>::Value: ::sph::PairPoint<T, D>,
        }
    });
    let at_name = match &at_field {
        Some(at) => {
            let name = at.to_string();
            quote!(::core::option::Option::Some(#name))
        }
        None => quote!(::core::option::Option::None),
    };
    let imp = quote! {
        impl<T: ::sph::Real, const D: usize, __A, __B, #(#law_bounds),*>
            ::sph::PairTerm<T, D, __A, __B> for #term_ty
        where
            __A: ::sph::ParticleSystem<T, D>,
            __B: ::sph::ParticleSystem<T, D>,
            #needs_reference
            #at_vector
            #(#bounds)*
        {
            const NAME: &'static str = #fname;
            const AT: ::core::option::Option<&'static str> = #at_name;
            const READS_A: &'static [&'static str] = #reads_a;
            const READS_B: &'static [&'static str] = #reads_b;
            const WRITES: &'static [&'static str] = #writes;
            const USES_W: bool = #uses_w;
            const USES_DW: bool = #uses_dw;
            const INITIAL: bool = #initial;
            const WGSL: &'static str = #wgsl;
            fn wgsl_functions(out: &mut ::std::vec::Vec<&'static str>) {
                #deps
                #( <#law_names as ::sph::Law>::collect_law(out); )*
            }
            #[inline(always)]
            #[allow(unused_variables, unused_mut, unused_parens, clippy::all)]
            unsafe fn eval(
                __a: &<__A as ::sph::ParticleSystem<T, D>>::Ptrs,
                __i: usize,
                __b: &<__B as ::sph::ParticleSystem<T, D>>::Ptrs,
                __j: usize,
                __k: &::sph::Pair<T, D>,
                __acc: &mut <__A as ::sph::ParticleSystem<T, D>>::Acc,
            ) {
                #body
            }
        }
    };
    // The other pairs the term lists: the first fixes the fields' kinds, the impl checks it.
    let others = a_types
        .iter()
        .flat_map(|a| b_types.iter().map(move |b| quote!(#a, #b)))
        .skip(1);
    let serves = serves(
        &term_ty,
        quote!(A: ::sph::ParticleSystem<T, D>, B: ::sph::ParticleSystem<T, D>),
        quote!(::sph::PairTerm<T, D, A, B>),
        others,
        bt.span(),
    );
    let reference = initial.then(|| kt.span());
    let checks = declaration_checks(
        &u.accesses,
        &a_types,
        &b_types,
        reference,
        quote!(#(#law_bounds),*),
        serves,
    );
    // `PairAt<field>`'s field is a vector in every system the term serves, checked here at
    // the user's token.
    let point_checks = at_field.as_ref().map(|at| {
        let key = name_type(&at.to_string(), at.span());
        let calls = a_types.iter().map(|t| {
            respan(
                quote!(__pair_point::<T, D, <<#t as ::sph::ParticleSystem<T, D>>::Ptrs as ::sph::Field<#key>>::Value>();),
                at.span(),
            )
        });
        quote! {
            const _: () = {
                #[allow(dead_code)]
                fn __pair_point<T: ::sph::Real, const D: usize, V: ::sph::PairPoint<T, D>>() {}
                #[allow(dead_code)]
                fn __check_point<T: ::sph::Real, const D: usize>() {
                    #(#calls)*
                }
            };
        }
    });
    let info = info_fn(
        &f,
        &sname,
        TermShape {
            declaration: "pair",
            laws: &laws,
            a_types: &a_types,
            b_types: &b_types,
            reads_a: &reads_a,
            reads_b: &reads_b,
            writes: &writes,
        },
    );
    Ok(term_item(
        &f,
        &sname,
        &law_names,
        imp,
        quote!(#checks #point_checks #info),
    ))
}

/// An update's or a step limit's type, impl, checks and `info()`: a term of one system
/// (`bound` its trait, of the system `A`), listing `systems` at the user's type `at`.
fn one_system_term(
    f: &ItemFn,
    sname: &syn::Ident,
    imp: TokenStream,
    bound: TokenStream,
    accesses: &[Access],
    (systems, at): (&[SystemType], proc_macro2::Span),
    (declaration, reads, writes): (&str, &TokenStream, &TokenStream),
) -> TokenStream {
    let others = systems.iter().skip(1).map(|a| quote!(#a));
    let serves = serves(
        &quote!(#sname),
        quote!(A: ::sph::ParticleSystem<T, D>),
        bound,
        others,
        at,
    );
    let checks = declaration_checks(accesses, systems, &[], None, quote!(), serves);
    let info = info_fn(
        f,
        sname,
        TermShape {
            declaration,
            laws: &[],
            a_types: systems,
            b_types: &[],
            reads_a: reads,
            reads_b: &quote!(&[]),
            writes,
        },
    );
    term_item(f, sname, &[], imp, quote!(#checks #info))
}

/// `&Pair` (current configuration) or `&InitialPair` (reference configuration).
/// The pair geometry a term declares: `k: &Pair` (current positions), `k: &InitialPair`
/// (reference positions: true), or `k: &PairAt<field>` (current positions, the particle's
/// taken from its vector field `field` instead: the field).
fn pair_kind(ty: &Type) -> syn::Result<(bool, Option<syn::Ident>)> {
    let segment = match ty {
        Type::Reference(r) if r.mutability.is_none() => match &*r.elem {
            Type::Path(p) => p.path.segments.last(),
            _ => None,
        },
        _ => None,
    };
    let at_field = |s: &syn::PathSegment| match &s.arguments {
        syn::PathArguments::AngleBracketed(g) if g.args.len() == 1 => match &g.args[0] {
            syn::GenericArgument::Type(Type::Path(p)) => p.path.get_ident().cloned(),
            _ => None,
        },
        _ => None,
    };
    match segment {
        Some(s) if s.ident == "Pair" => Ok((false, None)),
        Some(s) if s.ident == "InitialPair" => Ok((true, None)),
        Some(s) if s.ident == "PairAt" => match at_field(s) {
            Some(field) => Ok((false, Some(field))),
            None => Err(syn::Error::new(
                s.span(),
                "`k: &PairAt<field>` names one vector field of the particle `a`, the point the pair's geometry is taken at",
            )),
        },
        _ => Err(syn::Error::new(
            ty.span(),
            "the pair geometry is `k: &Pair` (current positions), `k: &InitialPair` (reference positions) or `k: &PairAt<field>` (the particle `a` at its vector field `field`)",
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
    let bounds = field_bounds(&u.accesses, &a_types[0], None);
    let imp = quote! {
        impl<T: ::sph::Real, const D: usize, __A> ::sph::UpdateTerm<T, D, __A> for #sname
        where
            __A: ::sph::ParticleSystem<T, D>,
            #(#bounds)*
        {
            const NAME: &'static str = #fname;
            const READS: &'static [&'static str] = #reads;
            const WRITES: &'static [&'static str] = #writes;
            const WGSL: &'static str = #wgsl;
            fn wgsl_functions(out: &mut ::std::vec::Vec<&'static str>) { #deps }
            #[inline(always)]
            #[allow(unused_variables, unused_mut, unused_parens, clippy::all)]
            unsafe fn eval(__a: &<__A as ::sph::ParticleSystem<T, D>>::Ptrs, __i: usize) {
                #body
            }
        }
    };
    Ok(one_system_term(
        &f,
        &sname,
        imp,
        quote!(::sph::UpdateTerm<T, D, A>),
        &u.accesses,
        (&a_types, at.span()),
        ("update", &reads, &writes),
    ))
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
    let bounds = field_bounds(&tr.usage.accesses, &a_types[0], None);
    let imp = quote! {
        impl<T: ::sph::Real, const D: usize, __A> ::sph::StepLimitTerm<T, D, __A> for #sname
        where
            __A: ::sph::ParticleSystem<T, D>,
            #(#bounds)*
        {
            const NAME: &'static str = #fname;
            const READS: &'static [&'static str] = #reads;
            const WGSL: &'static str = #wgsl;
            fn wgsl_functions(out: &mut ::std::vec::Vec<&'static str>) { #deps }
            #[inline(always)]
            #[allow(unused_variables, unused_parens, clippy::all)]
            unsafe fn eval(
                __a: &<__A as ::sph::ParticleSystem<T, D>>::Ptrs,
                __i: usize,
                __k: &::sph::Step<T>,
            ) -> T {
                #body
            }
        }
    };
    Ok(one_system_term(
        &f,
        &sname,
        imp,
        quote!(::sph::StepLimitTerm<T, D, A>),
        &tr.usage.accesses,
        (&a_types, at.span()),
        ("step limit", &reads, &quote!(&[])),
    ))
}

pub fn function(f: ItemFn, law: Option<syn::Path>) -> syn::Result<TokenStream> {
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
    let rust_params: Vec<TokenStream> = params
        .iter()
        .zip(&kinds)
        .map(|(p, k)| {
            let id = format_ident!("{}", p);
            let t = rust_type(*k, proc_macro2::Span::call_site());
            quote!(#id: #t)
        })
        .collect();
    let rt = rust_type(ret_kind, ret.span());
    let deps = function_deps(&tr.usage.functions);
    let vis = &f.vis;
    let attrs = &f.attrs;
    // A law of a family: the family's trait calls it, and in WGSL its alias `law_<Family>`.
    let law_impl = law.map(|family| {
        let args = params
            .iter()
            .map(|p| format!("l_{p}"))
            .collect::<Vec<_>>()
            .join(", ");
        let alias = format!(
            "fn {}({wgsl_params}) -> {} {{\n    return {fname}({args});\n}}\n",
            law_alias(&family),
            wgsl_type(ret_kind)
        );
        let idents = params.iter().map(|p| format_ident!("{}", p));
        quote! {
            impl ::sph::Law for #fname {
                const ALIAS: &'static str = #alias;
            }
            impl #family for #fname {
                #[inline(always)]
                fn eval<T: ::sph::Real, const D: usize>(#(#rust_params),*) -> #rt {
                    #fname(#(#idents),*)
                }
            }
        }
    });
    // A law may leave some of its family's arguments unused.
    let unused = law_impl
        .as_ref()
        .map(|_| quote!(#[allow(unused_variables)]));
    Ok(quote! {
        #(#attrs)*
        #[inline(always)]
        #[allow(unused_parens, clippy::all)]
        #unused
        #vis fn #fname #generics (#(#rust_params),*) -> #rt { #body }
        #law_impl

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

/// `sph::law! { pub trait Family(x: Real, ...) -> Real; }`: the trait of a family of laws,
/// whose one function `eval` takes the family's arguments.
pub struct LawFamily {
    attrs: Vec<syn::Attribute>,
    vis: syn::Visibility,
    name: syn::Ident,
    args: Vec<(syn::Ident, Type)>,
    ret: Type,
}

impl syn::parse::Parse for LawFamily {
    fn parse(input: syn::parse::ParseStream) -> syn::Result<Self> {
        let attrs = input.call(syn::Attribute::parse_outer)?;
        let vis = input.parse()?;
        input.parse::<syn::Token![trait]>()?;
        let name = input.parse()?;
        let inner;
        syn::parenthesized!(inner in input);
        let mut args = Vec::new();
        while !inner.is_empty() {
            let n: syn::Ident = inner.parse()?;
            inner.parse::<syn::Token![:]>()?;
            let t: Type = inner.parse()?;
            args.push((n, t));
            if !inner.is_empty() {
                inner.parse::<syn::Token![,]>()?;
            }
        }
        input.parse::<syn::Token![->]>()?;
        let ret = input.parse()?;
        input.parse::<syn::Token![;]>()?;
        Ok(LawFamily {
            attrs,
            vis,
            name,
            args,
            ret,
        })
    }
}

pub fn law(family: LawFamily) -> syn::Result<TokenStream> {
    let params = family
        .args
        .iter()
        .map(|(n, t)| {
            let ty = rust_type(kind_of(t)?, t.span());
            Ok(quote!(#n: #ty))
        })
        .collect::<syn::Result<Vec<_>>>()?;
    let ret = rust_type(kind_of(&family.ret)?, family.ret.span());
    let (attrs, vis, name) = (&family.attrs, &family.vis, &family.name);
    Ok(quote! {
        #(#attrs)*
        #vis trait #name: ::sph::Law {
            #[allow(clippy::too_many_arguments)]
            fn eval<T: ::sph::Real, const D: usize>(#(#params),*) -> #ret;
        }
    })
}
