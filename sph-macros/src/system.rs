//! `#[sph::system]`: a particle system as struct-of-arrays storage.

use crate::formula::{kind_of, Kind};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use syn::{spanned::Spanned, Ident, ItemStruct};

#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    Position,
    Velocity,
    State,
    Aux,
    Constant,
    Param,
    Derivative,
    Advection,
    Reference,
}

impl Role {
    /// Given once and never written by a formula.
    fn is_given(self) -> bool {
        matches!(self, Role::Constant | Role::Reference)
    }
}

struct Field {
    name: Ident,
    kind: Kind,
    role: Role,
    vis: syn::Visibility,
    docs: Vec<syn::Attribute>,
    /// `#[param(default = 0.0)]`: the value a new system starts with (else unset).
    default: Option<syn::Expr>,
    /// `#[aux(or_zero)]`: zero (or what the user gave) where no pass writes it.
    or_zero: bool,
    /// The per-contact field this one is a slot of (`#[contact(slots = S)]`).
    group: Option<String>,
}

/// A per-contact field `#[contact(slots = S)] xi`: S values `xi_s` (integrated, so every
/// integrator advances them), S keys `xi_key_s` (the contact's neighbour id + 1, 0 for a
/// free slot) and the S rates `d_xi_s`.
struct ContactGroup {
    name: Ident,
    kind: Kind,
    values: Vec<Ident>,
    keys: Vec<Ident>,
    rates: Vec<Ident>,
}

const ROLES: &str =
    "#[position], #[velocity], #[advection], #[reference], #[state], #[aux], #[constant], #[param] or #[contact(slots = S)]";

pub fn expand(item: ItemStruct) -> syn::Result<TokenStream> {
    if !item.generics.params.is_empty() {
        return Err(syn::Error::new(
            item.generics.span(),
            "a particle system takes no generics: the macro adds the precision `T` and dimension `D`",
        ));
    }
    let syn::Fields::Named(named) = &item.fields else {
        return Err(syn::Error::new(
            item.span(),
            "a particle system is a struct with named fields",
        ));
    };
    // A group of fields (`#[include] wall: AdamiWallPressure`): the group's macro adds
    // its fields to the struct and declares the system again, with the next group if any.
    if let Some(at) = named
        .named
        .iter()
        .position(|f| f.attrs.iter().any(|a| a.path().is_ident("include")))
    {
        return include_group(&item, &named.named, at);
    }
    let mut fields = Vec::new();
    let mut contact_fields: Vec<(Ident, Kind, usize)> = Vec::new();
    for f in &named.named {
        let name = f.ident.clone().unwrap();
        let mut role = None;
        let mut docs = Vec::new();
        let mut default = None;
        let mut or_zero = false;
        let mut slots = None;
        for a in &f.attrs {
            let r = match a.path().get_ident().map(|i| i.to_string()).as_deref() {
                Some("contact") => {
                    let syntax = "a per-contact field is `#[contact(slots = S)]`, S the most contacts a particle keeps (1 to 32)";
                    let syn::Meta::List(_) = &a.meta else {
                        return Err(syn::Error::new(a.span(), syntax));
                    };
                    a.parse_nested_meta(|m| {
                        if m.path.is_ident("slots") {
                            let n: syn::LitInt = m.value()?.parse()?;
                            match n.base10_parse::<usize>()? {
                                s @ 1..=32 => slots = Some(s),
                                _ => return Err(syn::Error::new(n.span(), syntax)),
                            }
                            Ok(())
                        } else {
                            Err(m.error(syntax))
                        }
                    })?;
                    if slots.is_none() {
                        return Err(syn::Error::new(a.span(), syntax));
                    }
                    Role::State
                }
                Some("position") => Role::Position,
                Some("velocity") => Role::Velocity,
                Some("advection") => Role::Advection,
                Some("reference") => Role::Reference,
                Some("state") => Role::State,
                Some("aux") => {
                    if let syn::Meta::List(_) = &a.meta {
                        a.parse_nested_meta(|m| {
                            if m.path.is_ident("or_zero") {
                                or_zero = true;
                                Ok(())
                            } else {
                                Err(m.error(
                                    "an auxiliary field takes `#[aux]` (computed by a pass before \
                                     any pass reads it) or `#[aux(or_zero)]` (zero, or a value you \
                                     give, where no pass writes it)",
                                ))
                            }
                        })?;
                    }
                    Role::Aux
                }
                Some("constant") => Role::Constant,
                Some("param") => {
                    if let syn::Meta::List(_) = &a.meta {
                        a.parse_nested_meta(|m| {
                            if m.path.is_ident("default") {
                                default = Some(m.value()?.parse::<syn::Expr>()?);
                                Ok(())
                            } else {
                                Err(m.error(
                                    "a parameter takes `#[param]` or `#[param(default = 0.0)]`",
                                ))
                            }
                        })?;
                    }
                    Role::Param
                }
                Some("doc") => {
                    docs.push(a.clone());
                    continue;
                }
                _ => {
                    return Err(syn::Error::new(
                        a.span(),
                        format!("unknown field role; use {ROLES}"),
                    ))
                }
            };
            if role.replace(r).is_some() {
                return Err(syn::Error::new(a.span(), "a field has exactly one role"));
            }
        }
        let Some(role) = role else {
            return Err(syn::Error::new(
                name.span(),
                format!("field `{name}` needs a role: {ROLES}"),
            ));
        };
        if name.to_string().starts_with("d_") || name.to_string().starts_with("k_") {
            return Err(syn::Error::new(
                name.span(),
                "names starting with `d_` (derivatives) or `k_` (integrator registers) are made by the macro; choose another name",
            ));
        }
        let kind = kind_of(&f.ty)?;
        if matches!(
            role,
            Role::Position | Role::Velocity | Role::Advection | Role::Reference
        ) && kind != Kind::Vector
        {
            return Err(syn::Error::new(
                f.ty.span(),
                "a position, velocity, advection velocity or reference position is a `Vector`",
            ));
        }
        if role == Role::Param && kind == Kind::Matrix {
            return Err(syn::Error::new(
                f.ty.span(),
                "a parameter is a `Real` or a `Vector`",
            ));
        }
        if let Some(n) = slots {
            // The slots as fields of their own: storage, gather, the GPU's layout and the
            // integrators need nothing new.
            let group = Some(name.to_string());
            for s in 0..n {
                fields.push(Field {
                    name: format_ident!("{}_{}", name, s, span = name.span()),
                    kind,
                    role: Role::State,
                    vis: f.vis.clone(),
                    docs: docs.clone(),
                    default: None,
                    or_zero: false,
                    group: group.clone(),
                });
            }
            for s in 0..n {
                fields.push(Field {
                    name: format_ident!("{}_key_{}", name, s, span = name.span()),
                    kind: Kind::Real,
                    role: Role::Aux,
                    vis: f.vis.clone(),
                    docs: vec![],
                    default: None,
                    or_zero: true,
                    group: group.clone(),
                });
            }
            contact_fields.push((name, kind, n));
            continue;
        }
        fields.push(Field {
            name,
            kind,
            role,
            vis: f.vis.clone(),
            docs,
            default,
            or_zero,
            group: None,
        });
    }
    let positions: Vec<_> = fields.iter().filter(|f| f.role == Role::Position).collect();
    if positions.len() != 1 {
        return Err(syn::Error::new(
            item.ident.span(),
            "a particle system needs exactly one `#[position] x: Vector` field: the neighbour search uses it",
        ));
    }
    let pos = positions[0].name.clone();
    let velocities: Vec<_> = fields.iter().filter(|f| f.role == Role::Velocity).collect();
    if velocities.len() > 1 {
        return Err(syn::Error::new(
            velocities[1].name.span(),
            "at most one #[velocity] field",
        ));
    }
    let vel = velocities.first().map(|f| f.name.clone());
    // The advection velocity (a transport velocity) moves the particles instead of the
    // velocity, in scenes whose terms compute it (it is allocated only then).
    let advections: Vec<_> = fields
        .iter()
        .filter(|f| f.role == Role::Advection)
        .collect();
    if advections.len() > 1 || (!advections.is_empty() && vel.is_none()) {
        return Err(syn::Error::new(
            advections.last().unwrap().name.span(),
            "at most one #[advection] field, in a system with a #[velocity] field",
        ));
    }
    let adv = advections.first().map(|f| f.name.clone());
    // The reference (initial) positions, where pair terms with `k: &InitialPair` take their
    // geometry (total Lagrangian formulations).
    let references: Vec<_> = fields
        .iter()
        .filter(|f| f.role == Role::Reference)
        .collect();
    if references.len() > 1 {
        return Err(syn::Error::new(
            references[1].name.span(),
            "at most one #[reference] field",
        ));
    }
    let reference = references.first().map(|f| f.name.clone());
    // Derivatives of integrated fields (the position's derivative is the velocity).
    let mut derivs = Vec::new();
    for f in &fields {
        if matches!(f.role, Role::Velocity | Role::State) {
            derivs.push(Field {
                name: format_ident!("d_{}", f.name),
                kind: f.kind,
                role: Role::Derivative,
                vis: f.vis.clone(),
                docs: vec![],
                default: None,
                or_zero: false,
                group: f.group.as_ref().map(|g| format!("d_{g}")),
            });
        }
    }
    fields.extend(derivs);
    // A bit per field in `::sph::FieldMask` (u128): the masks below take their type from it.
    if fields.len() > 128 {
        return Err(syn::Error::new(
            item.ident.span(),
            "a particle system has at most 128 fields",
        ));
    }

    let name = &item.ident;
    let vis = &item.vis;
    let attrs = &item.attrs;
    let ptrs = format_ident!("{}Ptrs", name);
    let acc = format_ident!("{}Acc", name);
    let ty = |k: Kind| crate::formula::rust_type(k, proc_macro2::Span::call_site());

    let per_particle: Vec<&Field> = fields.iter().filter(|f| f.role != Role::Param).collect();
    let params: Vec<&Field> = fields.iter().filter(|f| f.role == Role::Param).collect();
    // A per-contact field's rates are summed per contact, its keys written at the store:
    // the code below for `contacts`, not this.
    let accumulated: Vec<&Field> = fields
        .iter()
        .filter(|f| matches!(f.role, Role::Aux | Role::Advection | Role::Derivative))
        .filter(|f| f.group.is_none())
        .collect();
    let contacts: Vec<ContactGroup> = contact_fields
        .iter()
        .map(|(n, kind, slots)| ContactGroup {
            name: n.clone(),
            kind: *kind,
            values: (0..*slots).map(|s| format_ident!("{}_{}", n, s)).collect(),
            keys: (0..*slots)
                .map(|s| format_ident!("{}_key_{}", n, s))
                .collect(),
            rates: (0..*slots)
                .map(|s| format_ident!("d_{}_{}", n, s))
                .collect(),
        })
        .collect();
    let integrated: Vec<&Field> = fields
        .iter()
        .filter(|f| matches!(f.role, Role::Velocity | Role::State))
        .collect();

    let storage_fields = per_particle.iter().map(|f| {
        let (n, t, v, d) = (&f.name, ty(f.kind), &f.vis, &f.docs);
        quote! { #(#d)* #v #n: ::std::vec::Vec<#t>, }
    });
    let param_fields = params.iter().map(|f| {
        let (n, t, v, d) = (&f.name, ty(f.kind), &f.vis, &f.docs);
        quote! { #(#d)* #v #n: #t, }
    });
    let reg_names: Vec<Ident> = std::iter::once(&pos)
        .chain(integrated.iter().map(|f| &f.name))
        .map(|n| format_ident!("k_{}", n))
        .collect();
    let reg_types: Vec<TokenStream> = std::iter::once(Kind::Vector)
        .chain(integrated.iter().map(|f| f.kind))
        .map(ty)
        .collect();
    let new_fields = per_particle.iter().filter(|f| f.name != pos).map(|f| {
        let n = &f.name;
        quote! { #n: ::std::vec::Vec::new(), }
    });
    let new_params = params.iter().map(|f| {
        let n = &f.name;
        match &f.default {
            Some(d) => quote! { #n: ::sph::dsl::Unset::with_default(#d), },
            None => quote! { #n: ::sph::dsl::Unset::unset(), },
        }
    });

    let field_infos = fields.iter().map(|f| {
        let n = f.name.to_string();
        let role = match f.role {
            Role::Position => quote!(Position),
            Role::Velocity => quote!(Velocity),
            Role::State => quote!(State),
            Role::Aux => quote!(Aux),
            Role::Constant => quote!(Constant),
            Role::Param => quote!(Param),
            Role::Derivative => quote!(Derivative),
            Role::Advection => quote!(Advection),
            Role::Reference => quote!(Reference),
        };
        let kind = match f.kind {
            Kind::Real => quote!(Scalar),
            Kind::Vector => quote!(Vector),
            Kind::Matrix => quote!(Matrix),
        };
        let or_zero = f.or_zero;
        let group = f.group.clone().unwrap_or_default();
        quote! { ::sph::FieldInfo { name: #n, role: ::sph::Role::#role, kind: ::sph::FieldKind::#kind, or_zero: #or_zero, group: #group }, }
    });
    let index_of = |n: &Ident| fields.iter().position(|f| &f.name == n).unwrap();

    let ptr_fields = per_particle.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        quote! { pub #n: *mut #t, }
    });
    let ptr_params = params.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        quote! { pub #n: #t, }
    });
    let ptr_init = per_particle.iter().map(|f| {
        let n = &f.name;
        quote! { #n: self.#n.as_mut_ptr(), }
    });
    let ptr_param_init = params.iter().map(|f| {
        let n = &f.name;
        quote! { #n: self.#n, }
    });
    let acc_fields = accumulated.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        quote! { pub #n: #t, }
    });
    let acc_zero = accumulated.iter().map(|f| {
        let n = &f.name;
        quote! { #n: ::sph::dsl::Zero::zero(), }
    });
    let acc_add = accumulated.iter().map(|f| {
        let n = &f.name;
        let bit = index_of(n) as u32;
        quote! {
            if mask & (1 << #bit) != 0 { *p.#n.add(i) += acc.#n; }
        }
    });
    let batch = format_ident!("{}AccBatch", name);
    let batch_fields = accumulated.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        quote! { pub #n: [#t; ::sph::PAIR_BATCH], }
    });
    let acc_store = accumulated.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        let bit = index_of(n) as u32;
        quote! {
            if mask & (1 << #bit) != 0 {
                ::core::ptr::addr_of_mut!((*batch).#n).cast::<#t>().add(k).write(c.#n);
            }
        }
    });
    let acc_merge = accumulated.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        let bit = index_of(n) as u32;
        quote! {
            if mask & (1 << #bit) != 0 {
                let p = ::core::ptr::addr_of!((*batch).#n).cast::<#t>();
                for k in 0..m { acc.#n += *p.add(k); }
            }
        }
    });
    let contact = contact_code(&contacts, &ptrs, &acc, |n| index_of(n) as u32);
    let (contact_acc_fields, contact_acc_zero, contact_acc_add) =
        (&contact.acc_fields, &contact.acc_zero, &contact.acc_add);
    let (contact_batch_fields, contact_acc_store, contact_acc_merge, contact_impls) = (
        &contact.batch_fields,
        &contact.acc_store,
        &contact.acc_merge,
        &contact.impls,
    );
    // A batch of neighbours' fields, copied from the storage (`ParticleSystem::Stage`).
    let stage = format_ident!("{}Stage", name);
    let stage_fields = per_particle.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        quote! { pub #n: [::core::mem::MaybeUninit<#t>; ::sph::PAIR_BATCH], }
    });
    let stage_copy = per_particle.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        let bit = index_of(n) as u32;
        quote! {
            if mask & (1 << #bit) != 0 {
                let to = ::core::ptr::addr_of_mut!((*stage).#n).cast::<#t>();
                for k in 0..m { to.add(k).write(*p.#n.add(*js.add(k) as usize)); }
            }
        }
    });
    let staged_init = per_particle.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        quote! { #n: ::core::ptr::addr_of_mut!((*stage).#n).cast::<#t>(), }
    });
    let staged_param_init = params.iter().map(|f| {
        let n = &f.name;
        quote! { #n: p.#n, }
    });
    let alloc_arms = per_particle.iter().map(|f| {
        let n = &f.name;
        let i = index_of(n);
        quote! { #i => ::sph::storage::allocate(&mut self.#n, n), }
    });
    let allocated_arms = per_particle.iter().map(|f| {
        let n = &f.name;
        let i = index_of(n);
        quote! { #i => self.#n.len() == self.#pos.len(), }
    });
    let zero_arms = per_particle.iter().map(|f| {
        let n = &f.name;
        let i = index_of(n);
        quote! { #i => ::sph::storage::fill_zero(&mut self.#n), }
    });
    let data_arms = fields.iter().map(|f| {
        let n = &f.name;
        let i = index_of(n);
        let variant = match (f.role == Role::Param, f.kind) {
            (false, Kind::Real) => quote!(Scalar(&self.#n)),
            (false, Kind::Vector) => quote!(Vector(&self.#n)),
            (false, Kind::Matrix) => quote!(Matrix(&self.#n)),
            (true, Kind::Real) => quote!(ParamScalar(self.#n)),
            (true, _) => quote!(ParamVector(self.#n)),
        };
        quote! { #i => ::sph::FieldData::#variant, }
    });
    let data_mut_arms = fields.iter().filter(|f| f.role != Role::Param).map(|f| {
        let n = &f.name;
        let i = index_of(n);
        let variant = match f.kind {
            Kind::Real => quote!(Scalar(&mut self.#n)),
            Kind::Vector => quote!(Vector(&mut self.#n)),
            Kind::Matrix => quote!(Matrix(&mut self.#n)),
        };
        quote! { #i => ::sph::FieldDataMut::#variant, }
    });
    let kicks = integrated.iter().map(|f| {
        let n = &f.name;
        let d = format_ident!("d_{}", n);
        quote! { ::sph::storage::axpy(&mut self.#n, &self.#d, dt); }
    });
    // The position's rate: the advection velocity where a term computes it, else the velocity.
    let rate = |v: &Ident| match &adv {
        Some(a) => quote! {
            if self.#a.len() == self.#pos.len() { &self.#a } else { &self.#v }
        },
        None => quote! { &self.#v },
    };
    let drift = match &vel {
        Some(v) => {
            let r = rate(v);
            quote! { let rate = #r; ::sph::storage::axpy(&mut self.#pos, rate, dt); }
        }
        None => quote! {},
    };
    let lsrk = {
        let mut steps = Vec::new();
        if let Some(v) = &vel {
            let k = format_ident!("k_{}", pos);
            let r = rate(v);
            steps.push(quote! { let rate = #r; ::sph::storage::lsrk_stage(&mut self.#pos, &mut self.#k, rate, a, b, dt); });
        }
        for f in &integrated {
            let n = &f.name;
            let d = format_ident!("d_{}", n);
            let k = format_ident!("k_{}", n);
            steps.push(quote! { ::sph::storage::lsrk_stage(&mut self.#n, &mut self.#k, &self.#d, a, b, dt); });
        }
        steps
    };
    // The neighbour search's reorder (`Scene::set_cell_sort`) and the particles that come
    // and go (open boundaries): every per-particle vector, the integrator's registers
    // included, gathered in the same order.
    let gathers = per_particle
        .iter()
        .map(|f| {
            let n = &f.name;
            let bit = index_of(n) as u32;
            quote! { ::sph::storage::gather(&mut self.#n, order, n, keep & (1 << #bit) != 0); }
        })
        .chain(
            reg_names
                .iter()
                .map(|n| quote! { ::sph::storage::gather(&mut self.#n, order, n, false); }),
        );
    let max_speed = match &vel {
        Some(v) => quote! { ::sph::storage::max_norm(&self.#v) },
        None => quote! { ::sph::dsl::Zero::zero() },
    };
    let velocity_ptr = match &vel {
        Some(v) => quote! { ::core::option::Option::Some(*p.#v.add(i)) },
        None => quote! { ::core::option::Option::None },
    };
    // `k.v_ab` reads a vector field `v` on both sides of a pair.
    let pair_velocity = per_particle
        .iter()
        .find(|f| f.name == "v" && f.kind == Kind::Vector)
        .map(|f| {
            let n = &f.name;
            quote! {
                impl<T: ::sph::Real, const D: usize> ::sph::dsl::PairVelocity<T, D> for #ptrs<T, D> {
                    #[inline(always)]
                    unsafe fn pair_velocity(&self, i: usize) -> ::sph::Vector<T, D> { *self.#n.add(i) }
                }
            }
        });
    // Every field by name (`sph::Field`, `sph::FieldPlace`, `sph::Accumulates`), which is
    // how terms reach them: a term then serves any system with the fields it reads.
    let named_fields = fields.iter().map(|f| {
        let (n, t) = (&f.name, ty(f.kind));
        let key = crate::formula::name_type(&n.to_string(), proc_macro2::Span::call_site());
        // A field given once is written through `GivenOnce`, a parameter through
        // `SystemParameter`: formulas cannot store into either, so the compiler says so at
        // the user's field (and a parameter's place, which no formula compiles to, never
        // runs).
        let (value, place, at) = match f.role {
            Role::Param => (
                quote!(self.#n),
                quote!(::sph::dsl::SystemParameter<#t>),
                quote!(unreachable!("a formula cannot write a parameter")),
            ),
            r if r.is_given() => (
                quote!(*self.#n.add(i)),
                quote!(::sph::dsl::GivenOnce<#t>),
                quote!(&mut *(self.#n.add(i) as *mut Self::Place)),
            ),
            _ => (
                quote!(*self.#n.add(i)),
                quote!(#t),
                quote!(&mut *self.#n.add(i)),
            ),
        };
        let access = quote! {
            impl<T: ::sph::Real, const D: usize> ::sph::Field<#key> for #ptrs<T, D> {
                type Value = #t;
                #[inline(always)]
                #[allow(unused_variables)]
                unsafe fn get(&self, i: usize) -> #t { #value }
            }
            impl<T: ::sph::Real, const D: usize> ::sph::FieldPlace<#key> for #ptrs<T, D> {
                type Place = #place;
                #[inline(always)]
                #[allow(unused_variables)]
                unsafe fn place(&self, i: usize) -> &mut Self::Place { #at }
            }
        };
        let accumulates = accumulated.iter().any(|a| a.name == f.name).then(|| {
            quote! {
                impl<T: ::sph::Real, const D: usize> ::sph::Accumulates<#key> for #acc<T, D> {
                    type Value = #t;
                    #[inline(always)]
                    fn slot(&mut self) -> &mut #t { &mut self.#n }
                }
            }
        });
        quote! { #access #accumulates }
    });
    let type_name = name.to_string();
    let (reference_fn, has_reference) = match &reference {
        Some(r) => (
            quote! { *p.#r.add(i) },
            quote! { impl<T: ::sph::Real, const D: usize> ::sph::HasReference for #name<T, D> {} },
        ),
        None => (quote! { *p.#pos.add(i) }, quote! {}),
    };

    Ok(quote! {
        #(#attrs)*
        // Field names are the formulas' symbols (`T` for a temperature, `E`): as the user
        // spells them, in the struct, its derivatives and its views.
        #[allow(non_snake_case)]
        #vis struct #name<T: ::sph::Real, const D: usize> {
            #(#storage_fields)*
            #(#param_fields)*
            #( #[doc(hidden)] #reg_names: ::std::vec::Vec<#reg_types>, )*
        }

        impl<T: ::sph::Real, const D: usize> #name<T, D> {
            /// A system of `x.len()` particles at these positions; every other field starts
            /// unallocated (the scene allocates what its terms use), parameters at their
            /// declared default or unset (`Scene::prepare` refuses a scene whose terms read
            /// an unset one).
            pub fn new(#pos: ::std::vec::Vec<::sph::Vector<T, D>>) -> Self {
                Self {
                    #pos,
                    #(#new_fields)*
                    #(#new_params)*
                    #( #reg_names: ::std::vec::Vec::new(), )*
                }
            }
        }

        /// Raw views of the storage, one slot per particle: a pass writes only the slot of
        /// the particle it computes (gather), which makes parallel writes disjoint.
        #[doc(hidden)]
        #[derive(Clone, Copy)]
        #[allow(non_snake_case)]
        pub struct #ptrs<T: ::sph::Real, const D: usize> {
            #(#ptr_fields)*
            #(#ptr_params)*
        }
        unsafe impl<T: ::sph::Real, const D: usize> Send for #ptrs<T, D> {}
        unsafe impl<T: ::sph::Real, const D: usize> Sync for #ptrs<T, D> {}

        /// What one particle accumulates over its neighbours in a pair pass.
        #[doc(hidden)]
        #[derive(Clone, Copy)]
        #[allow(non_snake_case)]
        pub struct #acc<T: ::sph::Real, const D: usize> {
            #(#acc_fields)*
            #contact_acc_fields
            #[doc(hidden)]
            pub __dim: ::core::marker::PhantomData<[T; D]>,
        }

        /// A batch of pairs' contributions, a field per array (`ParticleSystem::AccBatch`).
        #[doc(hidden)]
        #[allow(non_snake_case)]
        pub struct #batch<T: ::sph::Real, const D: usize> {
            #(#batch_fields)*
            #contact_batch_fields
            pub __dim: ::core::marker::PhantomData<[T; D]>,
        }

        /// A batch of neighbours' fields, a field per array (`ParticleSystem::Stage`).
        #[doc(hidden)]
        #[allow(non_snake_case)]
        pub struct #stage<T: ::sph::Real, const D: usize> {
            #(#stage_fields)*
            pub __dim: ::core::marker::PhantomData<[T; D]>,
        }

        #[allow(non_snake_case)]
        impl<T: ::sph::Real, const D: usize> ::sph::ParticleSystem<T, D> for #name<T, D> {
            const TYPE_NAME: &'static str = #type_name;
            const FIELDS: &'static [::sph::FieldInfo] = &[#(#field_infos)*];
            type Ptrs = #ptrs<T, D>;
            type Acc = #acc<T, D>;
            type AccBatch = #batch<T, D>;
            type Stage = #stage<T, D>;

            fn len(&self) -> usize { self.#pos.len() }
            fn positions(&self) -> &[::sph::Vector<T, D>] { &self.#pos }
            fn ptrs(&mut self) -> Self::Ptrs {
                #ptrs { #(#ptr_init)* #(#ptr_param_init)* }
            }
            #[inline(always)]
            unsafe fn position(p: &Self::Ptrs, i: usize) -> ::sph::Vector<T, D> { *p.#pos.add(i) }
            #[inline(always)]
            unsafe fn velocity(p: &Self::Ptrs, i: usize) -> ::core::option::Option<::sph::Vector<T, D>> {
                #velocity_ptr
            }
            #[inline(always)]
            unsafe fn reference(p: &Self::Ptrs, i: usize) -> ::sph::Vector<T, D> { #reference_fn }
            #[inline(always)]
            fn acc_zero() -> Self::Acc {
                #acc { #(#acc_zero)* #contact_acc_zero __dim: ::core::marker::PhantomData }
            }
            #[inline(always)]
            unsafe fn acc_add(p: &Self::Ptrs, i: usize, acc: &Self::Acc, mask: ::sph::FieldMask) {
                #(#acc_add)*
                #contact_acc_add
            }
            #[inline(always)]
            unsafe fn acc_store(batch: *mut Self::AccBatch, k: usize, c: &Self::Acc, mask: ::sph::FieldMask) {
                #(#acc_store)*
                #contact_acc_store
            }
            #[inline(always)]
            unsafe fn acc_merge(acc: &mut Self::Acc, batch: *const Self::AccBatch, m: usize, mask: ::sph::FieldMask) {
                #(#acc_merge)*
                #contact_acc_merge
            }
            #[inline(always)]
            unsafe fn stage(p: &Self::Ptrs, stage: *mut Self::Stage, js: *const u32, m: usize, mask: ::sph::FieldMask) {
                #(#stage_copy)*
            }
            #[inline(always)]
            unsafe fn staged(p: &Self::Ptrs, stage: *mut Self::Stage) -> Self::Ptrs {
                #ptrs { #(#staged_init)* #(#staged_param_init)* }
            }
            fn allocate(&mut self, field: usize) {
                let n = self.#pos.len();
                match field { #(#alloc_arms)* _ => {} }
            }
            fn is_allocated(&self, field: usize) -> bool {
                match field { #(#allocated_arms)* _ => true }
            }
            fn zero_field(&mut self, field: usize) {
                match field { #(#zero_arms)* _ => {} }
            }
            fn field_data(&self, field: usize) -> ::sph::FieldData<'_, T, D> {
                match field { #(#data_arms)* _ => ::sph::FieldData::Missing }
            }
            fn field_data_mut(&mut self, field: usize) -> ::sph::FieldDataMut<'_, T, D> {
                match field { #(#data_mut_arms)* _ => ::sph::FieldDataMut::Missing }
            }
            fn kick(&mut self, dt: T) { #(#kicks)* }
            fn drift(&mut self, dt: T) { #drift }
            fn lsrk_stage(&mut self, a: T, b: T, dt: T) { #(#lsrk)* }
            fn gather(&mut self, order: &[u32], keep: ::sph::FieldMask) { let n = self.#pos.len(); #(#gathers)* }
            fn max_speed(&self) -> T { #max_speed }
        }
        #has_reference
        #pair_velocity
        #(#named_fields)*
        #contact_impls
    })
}

/// The code of the per-contact fields: the accumulator's entries (a key and a sum per
/// contact, in the pairs' order), and how they are stored.
#[derive(Default)]
struct ContactCode {
    acc_fields: TokenStream,
    acc_zero: TokenStream,
    acc_add: TokenStream,
    batch_fields: TokenStream,
    acc_store: TokenStream,
    acc_merge: TokenStream,
    impls: TokenStream,
}

fn contact_code(
    contacts: &[ContactGroup],
    ptrs: &Ident,
    acc: &Ident,
    bit_of: impl Fn(&Ident) -> u32,
) -> ContactCode {
    let mut c = ContactCode::default();
    let ty = |k: Kind| crate::formula::rust_type(k, proc_macro2::Span::call_site());
    for g in contacts {
        let t = ty(g.kind);
        let n = g.values.len();
        let rate = format_ident!("d_{}", g.name);
        let rate_key = format_ident!("d_{}_key", g.name);
        let bit = bit_of(&g.rates[0]);
        let (values, keys, rates) = (&g.values, &g.keys, &g.rates);
        let key_of = crate::formula::name_type(&g.name.to_string(), proc_macro2::Span::call_site());
        let rate_name =
            crate::formula::name_type(&rate.to_string(), proc_macro2::Span::call_site());
        c.acc_fields.extend(quote! {
            pub #rate: [#t; #n],
            pub #rate_key: [T; #n],
        });
        c.acc_zero.extend(quote! {
            #rate: [::sph::dsl::Zero::zero(); #n],
            #rate_key: [::sph::dsl::Zero::zero(); #n],
        });
        c.batch_fields.extend(quote! {
            pub #rate: [#t; ::sph::PAIR_BATCH],
            pub #rate_key: [T; ::sph::PAIR_BATCH],
        });
        // One pair names one contact: its entry is the first.
        c.acc_store.extend(quote! {
            if mask & (1 << #bit) != 0 {
                ::core::ptr::addr_of_mut!((*batch).#rate).cast::<#t>().add(k).write(c.#rate[0]);
                ::core::ptr::addr_of_mut!((*batch).#rate_key).cast::<T>().add(k).write(c.#rate_key[0]);
            }
        });
        c.acc_merge.extend(quote! {
            if mask & (1 << #bit) != 0 {
                let v = ::core::ptr::addr_of!((*batch).#rate).cast::<#t>();
                let key = ::core::ptr::addr_of!((*batch).#rate_key).cast::<T>();
                for k in 0..m {
                    if *key.add(k) != <T as ::sph::dsl::Zero>::zero() {
                        ::sph::ContactAccumulates::<#rate_name, T>::add(acc, *key.add(k), *v.add(k));
                    }
                }
            }
        });
        // A contact keeps its slot; slots no pair named are released; each new contact
        // takes the first free slot, from zero. In the entries' order: deterministic.
        c.acc_add.extend(quote! {
            if mask & (1 << #bit) != 0 {
                let zero = <T as ::sph::dsl::Zero>::zero();
                let keys: [*mut T; #n] = [#(p.#keys),*];
                let values: [*mut #t; #n] = [#(p.#values),*];
                let rates: [*mut #t; #n] = [#(p.#rates),*];
                let mut seen = [false; #n];
                let mut fresh = [0usize; #n];
                let mut new = 0;
                for e in 0..#n {
                    let key = acc.#rate_key[e];
                    if key == zero {
                        break;
                    }
                    match (0..#n).find(|&s| *keys[s].add(i) == key) {
                        Some(s) => {
                            seen[s] = true;
                            *rates[s].add(i) += acc.#rate[e];
                        }
                        None => {
                            fresh[new] = e;
                            new += 1;
                        }
                    }
                }
                for s in 0..#n {
                    if !seen[s] {
                        *keys[s].add(i) = zero;
                    }
                }
                let mut s = 0;
                for &e in &fresh[..new] {
                    while seen[s] {
                        s += 1;
                    }
                    seen[s] = true;
                    *keys[s].add(i) = acc.#rate_key[e];
                    *values[s].add(i) = ::sph::dsl::Zero::zero();
                    *rates[s].add(i) += acc.#rate[e];
                }
            }
        });
        c.impls.extend(quote! {
            impl<T: ::sph::Real, const D: usize> ::sph::ContactState<#key_of, T> for #ptrs<T, D> {
                type Value = #t;
                #[inline(always)]
                unsafe fn contact(&self, i: usize, key: T) -> #t {
                    #( if *self.#keys.add(i) == key { return *self.#values.add(i); } )*
                    ::sph::dsl::Zero::zero()
                }
            }
            impl<T: ::sph::Real, const D: usize> ::sph::ContactAccumulates<#rate_name, T> for #acc<T, D> {
                type Value = #t;
                /// Into the contact's entry, or the first free one; a contact beyond the
                /// slots keeps no history (its spring restarts from zero each pass).
                #[inline(always)]
                fn add(&mut self, key: T, value: #t) {
                    let zero = <T as ::sph::dsl::Zero>::zero();
                    for e in 0..#n {
                        if self.#rate_key[e] == key {
                            self.#rate[e] += value;
                            return;
                        }
                        if self.#rate_key[e] == zero {
                            self.#rate_key[e] = key;
                            self.#rate[e] = value;
                            return;
                        }
                    }
                }
            }
        });
    }
    c
}

/// The system with field `at` (`#[include] name: Group`) replaced by the group's fields:
/// a call of the group's macro (`#[sph::field_group]`) on the rest of the struct.
fn include_group(
    item: &ItemStruct,
    fields: &syn::punctuated::Punctuated<syn::Field, syn::Token![,]>,
    at: usize,
) -> syn::Result<TokenStream> {
    let marker = &fields[at];
    let include = marker
        .attrs
        .iter()
        .find(|a| a.path().is_ident("include"))
        .unwrap();
    if !matches!(include.meta, syn::Meta::Path(_)) || marker.attrs.len() > 1 + docs(marker) {
        return Err(syn::Error::new(
            include.span(),
            "a group of fields is included as `#[include] name: Group` (the group declared with #[sph::field_group]), without other roles",
        ));
    }
    let group = match &marker.ty {
        syn::Type::Path(p) if p.qself.is_none() && p.path.segments.iter().all(|s| s.arguments.is_empty()) => &p.path,
        other => {
            return Err(syn::Error::new(
                other.span(),
                "an included group is named by its path, without generics: `#[include] name: AdamiWallPressure`",
            ))
        }
    };
    // The group's fields take the marker's place.
    let before = fields.iter().take(at).map(|f| quote!(#f,));
    let after = fields.iter().skip(at + 1).map(|f| quote!(#f,));
    let (attrs, vis, name) = (&item.attrs, &item.vis, &item.ident);
    Ok(quote! {
        #group! {
            #[::sph::system]
            #(#attrs)*
            #vis struct #name { #(#before)* } { #(#after)* }
        }
    })
}

fn docs(f: &syn::Field) -> usize {
    f.attrs.iter().filter(|a| a.path().is_ident("doc")).count()
}

/// `#[sph::field_group]`: fields declared once that systems include with
/// `#[include] name: Group`. The group is a macro (exported at the crate's root) that adds
/// its fields to a system's struct.
pub fn field_group(item: ItemStruct) -> syn::Result<TokenStream> {
    if !item.generics.params.is_empty() {
        return Err(syn::Error::new(
            item.generics.span(),
            "a group of fields takes no generics",
        ));
    }
    let syn::Fields::Named(named) = &item.fields else {
        return Err(syn::Error::new(
            item.span(),
            "a group of fields is a struct with named fields",
        ));
    };
    for f in &named.named {
        if f.attrs.len() == docs(f) {
            return Err(syn::Error::new(
                f.ident.span(),
                format!(
                    "field `{}` needs a role: {ROLES}",
                    f.ident.as_ref().unwrap()
                ),
            ));
        }
    }
    let fields = named.named.iter().map(|f| quote!(#f,));
    let (attrs, name) = (&item.attrs, &item.ident);
    Ok(quote! {
        #(#attrs)*
        #[macro_export]
        macro_rules! #name {
            ($(#[$m:meta])* $v:vis struct $n:ident { $($before:tt)* } { $($after:tt)* }) => {
                $(#[$m])* $v struct $n { $($before)* #(#fields)* $($after)* }
            };
        }
    })
}
