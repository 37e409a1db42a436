//! Translation of a formula body (the checked subset of Rust) into Rust and WGSL.
//!
//! One walk over the syntax tree produces both outputs, so the CPU and the GPU run the same
//! formula. Anything outside the subset is a `syn::Error` spanned at the user's tokens.

use proc_macro2::{Span, TokenStream};
use quote::{quote, quote_spanned};
use std::collections::{BTreeSet, HashMap};
use syn::spanned::Spanned;
use syn::{BinOp, Expr, Lit, Stmt, UnOp};

/// What kind of declaration a body belongs to: it decides which names exist and what may be
/// written.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Context {
    /// `#[sph::pair]`: `a` (written through accumulation), `b` (read only), `k` (pair).
    Pair,
    /// `#[sph::update]`: `a` only, read and written at its own particle.
    Update,
    /// `#[sph::function]`: parameters only.
    Function,
    /// `#[sph::step_limit]`: `a` read only and `k` (the step's `h` and `cfl`); the last
    /// expression is the particle's bound on the step.
    StepLimit,
}

/// The names of the parameters of the declaration, as the user spelt them.
pub struct Names {
    pub a: Option<String>,
    pub b: Option<String>,
    pub k: Option<String>,
}

/// The fields each side reads and writes, and the pair quantities used; the runtime uses
/// them to allocate only what a scene needs and to check that a pass never reads what it
/// writes.
#[derive(Default)]
pub struct Usage {
    pub reads_a: BTreeSet<String>,
    pub reads_b: BTreeSet<String>,
    pub writes_a: BTreeSet<String>,
    pub pair: BTreeSet<String>,
    /// User DSL functions called: their WGSL is composed into every module that uses them.
    pub functions: BTreeSet<String>,
    /// How the body reaches each field, at the first place it does: the bounds a term's
    /// impl puts on the systems it serves.
    pub accesses: Vec<Access>,
}

/// The particle (`a`) or the neighbour (`b`).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Side {
    A,
    B,
}

/// How a body reaches a field: the runtime trait it goes through.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Reach {
    /// `sph::Field`: read at a particle.
    Read,
    /// `sph::FieldPlace`: written at a particle, in an update.
    Write,
    /// `sph::Accumulates`: summed over neighbours, in a pair term.
    Accumulate,
    /// `sph::dsl::PairVelocity`, for `k.v_ab`.
    PairVelocity,
    /// `sph::ContactState`: a per-contact field read as `a.xi[b]`.
    Contact,
    /// `sph::ContactAccumulates`: its rate, accumulated as `a.d_xi[b] += ...`.
    ContactAccumulate,
}

pub struct Access {
    pub side: Side,
    pub reach: Reach,
    pub name: String,
    pub span: Span,
}

impl Usage {
    pub(crate) fn reach(&mut self, side: Side, reach: Reach, name: &str, span: Span) {
        let known = self
            .accesses
            .iter()
            .any(|a| a.side == side && a.reach == reach && a.name == name);
        if !known {
            self.accesses.push(Access {
                side,
                reach,
                name: name.to_string(),
                span,
            });
        }
    }
}

/// A term's law parameter (`L` of `fn contact<L: NormalForce>`): calls `L(...)` go to
/// the law the term is instantiated with.
#[derive(Clone)]
pub struct LawParam {
    pub ident: syn::Ident,
    pub family: syn::Path,
}

pub struct Translator {
    ctx: Context,
    names: Names,
    laws: Vec<LawParam>,
    locals: Vec<HashMap<String, bool>>, // name -> mutable
    pub usage: Usage,
    indent: usize,
}

type R<T> = syn::Result<T>;

/// The term's hidden parameters, spanned where the macro was invoked (they are declared
/// there) whatever span the code around them takes: a field's token may come from a
/// `macro_rules!` that wrote part of the body, which would hide them otherwise.
struct Hidden(&'static str);
const A: Hidden = Hidden("__a");
const I: Hidden = Hidden("__i");
const B: Hidden = Hidden("__b");
const J: Hidden = Hidden("__j");
const K: Hidden = Hidden("__k");
const ACC: Hidden = Hidden("__acc");

impl quote::ToTokens for Hidden {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        tokens.extend(std::iter::once(proc_macro2::TokenTree::Ident(
            proc_macro2::Ident::new(self.0, Span::call_site()),
        )));
    }
}

/// The WGSL name of a law family's alias (`law_NormalForce`): what a term generic over
/// the family calls, and what each law of it defines.
pub fn law_alias(family: &syn::Path) -> String {
    let last = family.segments.last().map(|s| s.ident.to_string());
    format!("law_{}", last.unwrap_or_default())
}

/// A field's name as a type, `(Ch<'r'>, Ch<'h'>, Ch<'o'>)` for `rho`: the key of the
/// runtime's `Field`, `FieldPlace` and `Accumulates` traits, by which terms reach fields.
pub fn name_type(name: &str, span: Span) -> TokenStream {
    let chars = name.chars();
    quote_spanned!(span=> (#(::sph::Ch<#chars>,)*))
}

/// The pair quantities a formula may read from `k`, and their meaning (for error messages).
pub const PAIR_QUANTITIES: &[(&str, &str)] = &[
    ("r_ab", "x_a - x_b"),
    ("r", "|x_a - x_b|"),
    ("v_ab", "v_a - v_b (both systems need a field `v`)"),
    ("w", "kernel value W_ab"),
    ("dw", "kernel derivative dW/dr at |r_ab|"),
    ("grad_w", "kernel gradient with respect to x_a"),
    ("h", "smoothing length"),
];

/// What a step limit may read from `k`.
pub const STEP_QUANTITIES: &[(&str, &str)] =
    &[("h", "smoothing length"), ("cfl", "the run's CFL number")];

/// Names a formula might reach for (Rust's float methods, C's maths) that the library
/// does not have: a call to one is an error that says so, not a missing user function.
const NOT_IN_LIBRARY: &[&str] = &[
    "cbrt",
    "tan",
    "atan",
    "atan2",
    "asin",
    "acos",
    "sinh",
    "cosh",
    "log",
    "log10",
    "log2",
    "exp2",
    "floor",
    "ceil",
    "round",
    "trunc",
    "fract",
    "pow",
    "hypot",
    "signum",
    "cross",
    "length",
    "normalize",
];

pub fn library_names() -> String {
    crate::maths::names()
}

fn err<T>(span: impl Spanned, msg: impl std::fmt::Display) -> R<T> {
    Err(syn::Error::new(span.span(), msg))
}

/// A Rust float literal printed so WGSL reads it as a float too.
fn float_text(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

impl Translator {
    pub fn new(ctx: Context, names: Names, params: &[String]) -> Self {
        let mut scope = HashMap::new();
        for p in params {
            scope.insert(p.clone(), false);
        }
        Translator {
            ctx,
            names,
            laws: Vec::new(),
            locals: vec![scope],
            usage: Usage::default(),
            indent: 1,
        }
    }

    /// The term's law parameters.
    pub fn with_laws(mut self, laws: Vec<LawParam>) -> Self {
        self.laws = laws;
        self
    }

    fn local(&self, name: &str) -> Option<bool> {
        self.locals.iter().rev().find_map(|s| s.get(name).copied())
    }

    fn pad(&self) -> String {
        "    ".repeat(self.indent)
    }

    /// Translates a block of statements; in a function the last expression is returned.
    pub fn block(&mut self, block: &syn::Block, wgsl: &mut String) -> R<TokenStream> {
        self.locals.push(HashMap::new());
        let mut out = TokenStream::new();
        let n = block.stmts.len();
        for (idx, stmt) in block.stmts.iter().enumerate() {
            let last = idx + 1 == n;
            out.extend(self.stmt(stmt, last, wgsl)?);
        }
        self.locals.pop();
        Ok(out)
    }

    fn stmt(&mut self, stmt: &Stmt, last: bool, wgsl: &mut String) -> R<TokenStream> {
        match stmt {
            Stmt::Local(local) => {
                let (ident, mutable) = match &local.pat {
                    syn::Pat::Ident(p) if p.by_ref.is_none() && p.subpat.is_none() => {
                        (p.ident.clone(), p.mutability.is_some())
                    }
                    syn::Pat::Type(t) => {
                        return err(
                            &t.ty,
                            "types are inferred in a formula: write `let name = value;` without a type",
                        )
                    }
                    other => {
                        return err(
                            other,
                            "only `let name = value;` (or `let mut name = value;`) is allowed in a formula",
                        )
                    }
                };
                let Some(init) = &local.init else {
                    return err(
                        local,
                        "a `let` in a formula needs a value: `let name = value;`",
                    );
                };
                if init.diverge.is_some() {
                    return err(local, "`let ... else` is not part of the DSL");
                }
                let name = ident.to_string();
                if self.is_reserved(&name) {
                    return err(
                        &ident,
                        format!("`{name}` names a system or the pair; choose another name"),
                    );
                }
                let (r, w) = self.expr(&init.expr)?;
                self.locals
                    .last_mut()
                    .unwrap()
                    .insert(name.clone(), mutable);
                let kw = if mutable { "var" } else { "let" };
                wgsl.push_str(&format!("{}{kw} l_{name} = {w};\n", self.pad()));
                Ok(if mutable {
                    quote! { let mut #ident = #r; }
                } else {
                    quote! { let #ident = #r; }
                })
            }
            Stmt::Expr(e, semi) => {
                let returns = matches!(self.ctx, Context::Function | Context::StepLimit);
                if returns && last && semi.is_none() {
                    let (r, w) = self.expr(e)?;
                    wgsl.push_str(&format!("{}return {w};\n", self.pad()));
                    return Ok(r);
                }
                match e {
                    Expr::Assign(a) => self.assign(&a.left, None, &a.right, e, wgsl),
                    Expr::Binary(b) if is_compound(&b.op) => {
                        self.assign(&b.left, Some(&b.op), &b.right, e, wgsl)
                    }
                    Expr::If(i) => self.if_stmt(i, wgsl),
                    Expr::ForLoop(_) | Expr::While(_) | Expr::Loop(_) => err(
                        e,
                        "loops are not part of a formula: the runtime loops over particles and neighbours for you; write the body for one particle (or one pair)",
                    ),
                    Expr::Return(_) => err(
                        e,
                        "`return` is not part of a formula: in a function, the last expression is the result; in a pair or update, accumulate into `a`",
                    ),
                    _ => err(
                        e,
                        "a statement in a formula must be `let`, an assignment such as `a.d_rho += ...`, or an `if`",
                    ),
                }
            }
            Stmt::Item(i) => err(
                i,
                "items (fn, struct, use, ...) cannot be declared inside a formula",
            ),
            Stmt::Macro(m) => err(
                &m.mac.path,
                "macros are not part of a formula: use the maths library instead",
            ),
        }
    }

    fn is_reserved(&self, name: &str) -> bool {
        [&self.names.a, &self.names.b, &self.names.k]
            .iter()
            .any(|n| n.as_deref() == Some(name))
    }

    fn if_stmt(&mut self, i: &syn::ExprIf, wgsl: &mut String) -> R<TokenStream> {
        let (c, cw) = self.expr(&i.cond)?;
        wgsl.push_str(&format!("{}if ({cw}) {{\n", self.pad()));
        self.indent += 1;
        let then = self.block(&i.then_branch, wgsl)?;
        self.indent -= 1;
        let mut out = quote! { if #c { #then } };
        if let Some((_, else_branch)) = &i.else_branch {
            wgsl.push_str(&format!("{}}} else {{\n", self.pad()));
            self.indent += 1;
            let e = match &**else_branch {
                Expr::Block(b) => self.block(&b.block, wgsl)?,
                Expr::If(nested) => self.if_stmt(nested, wgsl)?,
                other => return err(other, "expected a block after `else`"),
            };
            self.indent -= 1;
            out = quote! { #out else { #e } };
        }
        wgsl.push_str(&format!("{}}}\n", self.pad()));
        Ok(out)
    }

    /// `lhs = rhs`, `lhs += rhs`, `lhs -= rhs`, `lhs *= rhs`.
    fn assign(
        &mut self,
        lhs: &Expr,
        op: Option<&BinOp>,
        rhs: &Expr,
        whole: &Expr,
        wgsl: &mut String,
    ) -> R<TokenStream> {
        let (r, w) = self.expr(rhs)?;
        let op_text = match op {
            None => "=",
            Some(BinOp::AddAssign(_)) => "+=",
            Some(BinOp::SubAssign(_)) => "-=",
            Some(BinOp::MulAssign(_)) => "*=",
            Some(other) => return err(other, "only `=`, `+=`, `-=` and `*=` assign in a formula"),
        };
        let span = op.map(|o| o.span()).unwrap_or_else(|| whole.span());
        let dsl_op = match op_text {
            "+=" => quote_spanned!(span=> ::sph::dsl::add_assign),
            "-=" => quote_spanned!(span=> ::sph::dsl::sub_assign),
            _ => quote_spanned!(span=> ::sph::dsl::mul_assign),
        };
        match lhs {
            Expr::Path(p) if p.path.get_ident().is_some() => {
                let ident = p.path.get_ident().unwrap();
                let name = ident.to_string();
                match self.local(&name) {
                    Some(true) => {}
                    Some(false) => {
                        return err(
                            ident,
                            format!(
                                "`{name}` is not mutable: declare it with `let mut {name} = ...;`"
                            ),
                        )
                    }
                    None => return err(ident, format!("unknown variable `{name}`")),
                }
                wgsl.push_str(&format!("{}l_{name} {op_text} {w};\n", self.pad()));
                Ok(if op.is_none() {
                    quote! { #ident = #r; }
                } else {
                    quote! { #dsl_op(&mut #ident, #r); }
                })
            }
            Expr::Field(f) => {
                let (owner, field) = self.field_parts(f)?;
                let fname = field.to_string();
                if Some(owner.as_str()) == self.names.b.as_deref() {
                    return err(
                        f,
                        format!(
                            "the neighbour `{owner}` is read only: a pair interaction writes only its own particle; write `{}.{fname} ...` and let the neighbour compute its own part",
                            self.names.a.as_deref().unwrap_or("a")
                        ),
                    );
                }
                if Some(owner.as_str()) == self.names.k.as_deref() {
                    return err(f, "the pair geometry is read only");
                }
                if Some(owner.as_str()) != self.names.a.as_deref() {
                    return err(
                        f,
                        format!("`{owner}` is not a particle system of this declaration"),
                    );
                }
                self.usage.writes_a.insert(fname.clone());
                match self.ctx {
                    Context::Pair => {
                        if op_text != "+=" && op_text != "-=" {
                            return err(
                                whole,
                                format!(
                                    "a pair interaction accumulates over neighbours: write `{owner}.{fname} += ...` (or `-=`), not `{op_text}`"
                                ),
                            );
                        }
                        let key = name_type(&fname, field.span());
                        self.usage
                            .reach(Side::A, Reach::Accumulate, &fname, field.span());
                        let acc = quote_spanned!(field.span()=> ::sph::Accumulates::<#key>::slot(#ACC));
                        wgsl.push_str(&format!("{}(*acc).{fname} {op_text} {w};\n", self.pad()));
                        Ok(quote! { #dsl_op(#acc, #r); })
                    }
                    Context::Update => {
                        let key = name_type(&fname, field.span());
                        self.usage
                            .reach(Side::A, Reach::Write, &fname, field.span());
                        let place = quote_spanned!(field.span()=> ::sph::FieldPlace::<#key>::place(#A, #I));
                        if op.is_none() {
                            wgsl.push_str(&format!("{}A_set_{fname}(i, {w});\n", self.pad()));
                            let store = quote_spanned!(field.span()=> ::sph::dsl::store);
                            Ok(quote! { #store(#place, #r); })
                        } else {
                            let bin = &op_text[..1];
                            self.usage.reads_a.insert(fname.clone());
                            wgsl.push_str(&format!(
                                "{}A_set_{fname}(i, A_{fname}(i) {bin} ({w}));\n",
                                self.pad()
                            ));
                            Ok(quote! { #dsl_op(#place, #r); })
                        }
                    }
                    Context::Function => err(f, "a function cannot write particle fields"),
                    Context::StepLimit => err(
                        f,
                        "a step limit only reads its particle: its last expression is the bound on the step",
                    ),
                }
            }
            Expr::Index(e) => {
                let Some(name) = self.contact_field(e)? else {
                    return err(
                        e,
                        "only a local variable or a field of `a` can be assigned, not a component: build the vector or matrix and assign it whole",
                    );
                };
                let fname = name.to_string();
                if !fname.starts_with("d_") || op_text != "+=" {
                    return err(
                        whole,
                        format!(
                            "a pair interaction accumulates the rate of a per-contact field: write `{}.d_{}[{}] += ...`",
                            self.names.a.as_deref().unwrap_or("a"),
                            fname.trim_start_matches("d_"),
                            self.names.b.as_deref().unwrap_or("b")
                        ),
                    );
                }
                let (key, key_w) = self.contact_key(e)?;
                self.usage.writes_a.insert(fname.clone());
                self.usage
                    .reach(Side::A, Reach::ContactAccumulate, &fname, name.span());
                let k = name_type(&fname, name.span());
                wgsl.push_str(&format!(
                    "{}contact_add_{fname}(acc, {key_w}, {w});\n",
                    self.pad()
                ));
                Ok(
                    quote_spanned!(name.span()=> ::sph::ContactAccumulates::<#k, T>::add(#ACC, #key, #r);),
                )
            }
            other => err(
                other,
                "only a local variable or a field of `a` can be assigned",
            ),
        }
    }

    /// `a.xi[b]` in a pair term: the per-contact field `xi` of `a` for its contact with
    /// `b` (its name), or None for any other indexing.
    fn contact_field(&self, e: &syn::ExprIndex) -> R<Option<syn::Ident>> {
        let (Expr::Field(f), Expr::Path(index)) = (&*e.expr, &*e.index) else {
            return Ok(None);
        };
        let Some(index) = index.path.get_ident() else {
            return Ok(None);
        };
        if Some(index.to_string().as_str()) != self.names.b.as_deref() {
            return Ok(None);
        }
        let (owner, field) = self.field_parts(f)?;
        if self.ctx != Context::Pair || Some(owner.as_str()) != self.names.a.as_deref() {
            return err(
                e,
                format!(
                    "a per-contact field is read as `{}.name[{index}]`, in a pair interaction: the particle's value for its contact with the neighbour",
                    self.names.a.as_deref().unwrap_or("a")
                ),
            );
        }
        Ok(Some(field))
    }

    /// The key of `b` in `a`'s contact slots: its `id` + 1 (0 marks a free slot).
    fn contact_key(&mut self, e: &syn::ExprIndex) -> R<(TokenStream, String)> {
        let b = syn::Ident::new(self.names.b.as_deref().unwrap_or("b"), e.index.span());
        let id = syn::Ident::new("id", e.index.span());
        let read: syn::ExprField = syn::parse_quote!(#b.#id);
        let (r, w) = self.field_read(&read)?;
        Ok((
            quote_spanned!(e.index.span()=> ::sph::dsl::add(#r, ::sph::dsl::lit::<T>(1.0))),
            format!("({w} + 1.0)"),
        ))
    }

    fn field_parts(&self, f: &syn::ExprField) -> R<(String, syn::Ident)> {
        let owner = match &*f.base {
            Expr::Path(p) if p.path.get_ident().is_some() => {
                p.path.get_ident().unwrap().to_string()
            }
            other => return err(other, "fields are read as `a.name`, `b.name` or `k.name`"),
        };
        let field = match &f.member {
            syn::Member::Named(i) => i.clone(),
            syn::Member::Unnamed(i) => return err(i, "fields have names, not numbers"),
        };
        Ok((owner, field))
    }

    /// Translates an expression; returns the Rust tokens and the WGSL text.
    pub fn expr(&mut self, e: &Expr) -> R<(TokenStream, String)> {
        match e {
            Expr::Lit(l) => self.lit(&l.lit),
            Expr::Paren(p) => {
                let (r, w) = self.expr(&p.expr)?;
                Ok((quote! { (#r) }, format!("({w})")))
            }
            Expr::Group(g) => self.expr(&g.expr),
            Expr::Path(p) => {
                let Some(ident) = p.path.get_ident() else {
                    return err(p, "paths are not part of a formula: use a local name or a field such as `a.rho`");
                };
                let name = ident.to_string();
                if self.local(&name).is_some() {
                    return Ok((quote! { #ident }, format!("l_{name}")));
                }
                if name == "PI" {
                    return Ok((
                        quote_spanned!(ident.span()=> ::sph::dsl::lit::<T>(::core::f64::consts::PI)),
                        float_text(std::f64::consts::PI),
                    ));
                }
                if self.is_reserved(&name) {
                    return err(ident, format!("`{name}` is a whole system or pair: read one of its fields, e.g. `{name}.x`"));
                }
                err(ident, format!("unknown name `{name}`: declare it with `let {name} = ...;` first"))
            }
            Expr::Field(f) => self.field_read(f),
            Expr::Unary(u) => {
                let (r, w) = self.expr(&u.expr)?;
                match &u.op {
                    UnOp::Neg(t) => Ok((quote_spanned!(t.span=> ::sph::dsl::neg(#r)), format!("(-{w})"))),
                    UnOp::Not(t) => Ok((quote_spanned!(t.span=> (!#r)), format!("(!{w})"))),
                    UnOp::Deref(t) => err(t, "references and dereferencing are not part of a formula"),
                    _ => err(u, "unsupported unary operator"),
                }
            }
            Expr::Binary(b) => self.binary(b),
            Expr::Call(c) => self.call(c),
            Expr::If(i) => {
                let Some((_, else_branch)) = &i.else_branch else {
                    return err(i, "an `if` used as a value needs an `else`");
                };
                let (c, cw) = self.expr(&i.cond)?;
                let (t, tw) = self.value_block(&i.then_branch)?;
                let (f, fw) = match &**else_branch {
                    Expr::Block(b) => self.value_block(&b.block)?,
                    other => self.expr(other)?,
                };
                Ok((quote! { if #c { #t } else { #f } }, format!("select({fw}, {tw}, {cw})")))
            }
            Expr::MethodCall(m) => err(
                &m.method,
                format!(
                    "method calls are not part of a formula: write `{}(x, ...)` with a function of the maths library ({})",
                    m.method,
                    library_names()
                ),
            ),
            Expr::Closure(c) => err(c, "closures are not part of a formula"),
            Expr::Reference(r) => err(r, "references are not part of a formula: values are copied"),
            Expr::ForLoop(_) | Expr::While(_) | Expr::Loop(_) => err(
                e,
                "loops are not part of a formula: the runtime loops over particles and neighbours for you",
            ),
            Expr::Return(r) => err(r, "`return` is not part of a formula: the last expression is the result"),
            Expr::Assign(a) => err(a, "an assignment is a statement: end it with `;`"),
            Expr::Index(i) => self.index(i),
            Expr::Cast(c) => err(c, "casts are not part of a formula: every number is a real"),
            Expr::Macro(m) => err(&m.mac.path, "macros are not part of a formula"),
            other => err(other, "this expression is not part of the formula language"),
        }
    }

    /// `v[i]`, a vector's component, and `m[(i, j)]`, a matrix's entry (row i, column j),
    /// with integer literals: a formula sees one particle `a` and one neighbour `b`, so
    /// nothing else is indexed.
    fn index(&mut self, e: &syn::ExprIndex) -> R<(TokenStream, String)> {
        if let Some(name) = self.contact_field(e)? {
            if name.to_string().starts_with("d_") {
                return err(
                    &name,
                    "a per-contact rate is being accumulated while pairs are summed, so it cannot be read in a pair interaction",
                );
            }
            let (key, key_w) = self.contact_key(e)?;
            let fname = name.to_string();
            self.usage.reads_a.insert(fname.clone());
            self.usage
                .reach(Side::A, Reach::Contact, &fname, name.span());
            let k = name_type(&fname, name.span());
            return Ok((
                quote_spanned!(name.span()=> ::sph::ContactState::<#k, T>::contact(#A, #I, #key)),
                format!("A_contact_{fname}(i, {key_w})"),
            ));
        }
        let literal = |x: &Expr| -> R<usize> {
            match x {
                Expr::Lit(syn::ExprLit { lit: Lit::Int(i), .. }) => {
                    let v: usize = i.base10_parse()?;
                    if v < 3 {
                        Ok(v)
                    } else {
                        err(i, "a component index is 0, 1 or 2 (at most three dimensions)")
                    }
                }
                other => err(
                    other,
                    "a component index is an integer literal: `v[0]` for a vector, `m[(0, 1)]` for a matrix (row, column)",
                ),
            }
        };
        if let Expr::Index(inner) = &*e.expr {
            return err(
                inner,
                "a matrix entry is `m[(row, column)]`, not `m[row][column]`",
            );
        }
        let (base, wgsl) = self.expr(&e.expr)?;
        let span = e.span();
        match &*e.index {
            Expr::Tuple(t) if t.elems.len() == 2 => {
                let (i, j) = (literal(&t.elems[0])?, literal(&t.elems[1])?);
                // WGSL's matrices are indexed by column, then row.
                Ok((
                    quote_spanned!(span=> ::sph::dsl::entry(#base, #i, #j)),
                    format!("({wgsl})[{j}][{i}]"),
                ))
            }
            Expr::Tuple(t) => err(t, "a matrix entry is `m[(row, column)]`"),
            other => {
                let i = literal(other)?;
                Ok((
                    quote_spanned!(span=> ::sph::dsl::component(#base, #i)),
                    format!("({wgsl})[{i}]"),
                ))
            }
        }
    }

    /// `{ expr }` as a value (the branches of an `if` expression).
    fn value_block(&mut self, b: &syn::Block) -> R<(TokenStream, String)> {
        match b.stmts.as_slice() {
            [Stmt::Expr(e, None)] => self.expr(e),
            _ => err(b, "a branch of an `if` used as a value must be a single expression: `if c { x } else { y }`"),
        }
    }

    fn lit(&mut self, lit: &Lit) -> R<(TokenStream, String)> {
        let span = lit.span();
        let v: f64 = match lit {
            Lit::Float(f) => f.base10_parse()?,
            Lit::Int(i) => i.base10_parse::<u64>()? as f64,
            Lit::Bool(b) => {
                let v = b.value;
                return Ok((quote! { #v }, v.to_string()));
            }
            other => return err(other, "only numbers and booleans are literals in a formula"),
        };
        Ok((
            quote_spanned!(span=> ::sph::dsl::lit::<T>(#v)),
            float_text(v),
        ))
    }

    fn field_read(&mut self, f: &syn::ExprField) -> R<(TokenStream, String)> {
        let (owner, field) = self.field_parts(f)?;
        let name = field.to_string();
        if Some(owner.as_str()) == self.names.k.as_deref() {
            let (quantities, what) = if self.ctx == Context::StepLimit {
                (STEP_QUANTITIES, "step")
            } else {
                (PAIR_QUANTITIES, "pair")
            };
            if !quantities.iter().any(|q| q.0 == name) {
                let list = quantities
                    .iter()
                    .map(|q| format!("`{}.{}` ({})", owner, q.0, q.1))
                    .collect::<Vec<_>>()
                    .join(", ");
                return err(
                    &field,
                    format!("the {what} has no quantity `{name}`; it has {list}"),
                );
            }
            self.usage.pair.insert(name.clone());
            if name == "v_ab" {
                self.usage.reads_a.insert("v".into());
                self.usage.reads_b.insert("v".into());
                let span = field.span();
                self.usage.reach(Side::A, Reach::PairVelocity, "v", span);
                self.usage.reach(Side::B, Reach::PairVelocity, "v", span);
                return Ok((
                    quote_spanned!(span=> ::sph::dsl::sub(
                        ::sph::dsl::PairVelocity::pair_velocity(#A, #I),
                        ::sph::dsl::PairVelocity::pair_velocity(#B, #J)
                    )),
                    "(A_v(i) - B_v(j))".into(),
                ));
            }
            let r = quote_spanned!(field.span()=> #K.#field);
            return Ok((r, format!("k.{name}")));
        }
        let (ptr, idx, side) = if Some(owner.as_str()) == self.names.a.as_deref() {
            self.usage.reads_a.insert(name.clone());
            self.usage.reach(Side::A, Reach::Read, &name, field.span());
            (quote!(#A), quote!(#I), "A")
        } else if Some(owner.as_str()) == self.names.b.as_deref() {
            self.usage.reads_b.insert(name.clone());
            self.usage.reach(Side::B, Reach::Read, &name, field.span());
            (quote!(#B), quote!(#J), "B")
        } else if self.local(&owner).is_some() {
            return err(
                f,
                "locals are reals, vectors or matrices: they have no fields",
            );
        } else {
            return err(
                &f.base,
                format!("`{owner}` is not a particle system of this declaration"),
            );
        };
        if name.starts_with("d_") && self.ctx == Context::Pair {
            return err(
                &field,
                "a derivative is being accumulated while pairs are summed, so it cannot be read in a pair interaction; read it in an update",
            );
        }
        let idx_w = if side == "A" { "i" } else { "j" };
        let key = name_type(&name, field.span());
        let r = quote_spanned!(field.span()=> ::sph::Field::<#key>::get(#ptr, #idx));
        Ok((r, format!("{side}_{name}({idx_w})")))
    }

    fn binary(&mut self, b: &syn::ExprBinary) -> R<(TokenStream, String)> {
        if is_compound(&b.op) {
            return err(b.op, "an assignment is a statement: end it with `;`");
        }
        let (l, lw) = self.expr(&b.left)?;
        let (r, rw) = self.expr(&b.right)?;
        let span = b.op.span();
        let (f, sym) = match b.op {
            BinOp::Add(_) => ("add", "+"),
            BinOp::Sub(_) => ("sub", "-"),
            BinOp::Mul(_) => ("mul", "*"),
            BinOp::Div(_) => ("div", "/"),
            BinOp::Lt(_) => ("", "<"),
            BinOp::Le(_) => ("", "<="),
            BinOp::Gt(_) => ("", ">"),
            BinOp::Ge(_) => ("", ">="),
            BinOp::Eq(_) => ("", "=="),
            BinOp::Ne(_) => ("", "!="),
            BinOp::And(_) => ("", "&&"),
            BinOp::Or(_) => ("", "||"),
            BinOp::Rem(_) => return err(b.op, "`%` is not part of the maths library"),
            _ => return err(b.op, "bit operations are not part of a formula"),
        };
        let w = format!("({lw} {sym} {rw})");
        if f.is_empty() {
            let op = &b.op;
            if sym == "&&" || sym == "||" {
                return Ok((quote! { (#l #op #r) }, w));
            }
            let cmp = syn::Ident::new(
                match sym {
                    "<" => "lt",
                    "<=" => "le",
                    ">" => "gt",
                    ">=" => "ge",
                    "==" => "eq",
                    _ => "ne",
                },
                span,
            );
            return Ok((quote_spanned!(span=> ::sph::dsl::#cmp(#l, #r)), w));
        }
        let f = syn::Ident::new(f, span);
        Ok((quote_spanned!(span=> ::sph::dsl::#f(#l, #r)), w))
    }

    fn call(&mut self, c: &syn::ExprCall) -> R<(TokenStream, String)> {
        let Expr::Path(p) = &*c.func else {
            return err(&c.func, "only named functions can be called in a formula");
        };
        let Some(ident) = p.path.get_ident() else {
            return err(p, format!("call functions by their plain name, imported with `use`; the maths library has {}", library_names()));
        };
        let name = ident.to_string();
        if name == "powi" {
            // The exponent stays an integer.
            if c.args.len() != 2 {
                return err(c, "`powi(x, n)` takes a real and an integer literal");
            }
            let (x, xw) = self.expr(&c.args[0])?;
            let n = match &c.args[1] {
                Expr::Lit(syn::ExprLit { lit: Lit::Int(i), .. }) => i.base10_parse::<i32>()?,
                Expr::Unary(syn::ExprUnary { op: UnOp::Neg(_), expr, .. }) => match &**expr {
                    Expr::Lit(syn::ExprLit { lit: Lit::Int(i), .. }) => -i.base10_parse::<i32>()?,
                    other => return err(other, "the exponent of `powi` must be an integer literal"),
                },
                other => return err(other, "the exponent of `powi` must be an integer literal; use `powf` for a real exponent"),
            };
            let span = ident.span();
            return Ok((
                quote_spanned!(span=> ::sph::dsl::powi(#x, #n)),
                format!("powi({xw}, {n})"),
            ));
        }
        let mut rs = Vec::new();
        let mut ws = Vec::new();
        for a in &c.args {
            let (r, w) = self.expr(a)?;
            rs.push(r);
            ws.push(w);
        }
        if let Some(law) = self.laws.iter().find(|l| l.ident == name) {
            // The law's Rust through its family's trait; in WGSL the alias the law defines.
            let family = &law.family;
            let span = ident.span();
            return Ok((
                quote_spanned!(span=> <#ident as #family>::eval::<T, D>(#(#rs),*)),
                format!("{}({})", law_alias(family), ws.join(", ")),
            ));
        }
        if let Some(lib) = crate::maths::find(&name) {
            if lib.args.len() != rs.len() {
                return err(
                    c,
                    format!(
                        "`{name}` takes {} argument(s) {}, not {}",
                        lib.args.len(),
                        crate::maths::signature(lib),
                        rs.len()
                    ),
                );
            }
            // The Rust function of an entry is `sph::dsl::<name>`.
            let f = syn::Ident::new(lib.name, ident.span());
            let span = ident.span();
            let call = if lib.args.is_empty() {
                quote_spanned!(span=> ::sph::dsl::#f::<T, D>())
            } else {
                quote_spanned!(span=> ::sph::dsl::#f(#(#rs),*))
            };
            return Ok((call, format!("{}({})", lib.wgsl, ws.join(", "))));
        }
        if NOT_IN_LIBRARY.contains(&name.as_str()) {
            return err(
                ident,
                format!(
                    "`{name}` is not in the maths library, which has {}: write it with those (a cube root is `powf(x, 1.0 / 3.0)`), or declare your own with #[sph::function]",
                    library_names()
                ),
            );
        }
        // A user DSL function: it must be declared with #[sph::function]; the trait bound
        // makes the compiler say so at this call otherwise.
        self.usage.functions.insert(name.clone());
        Ok((
            quote! { #ident(#(#rs),*) },
            format!("{name}({})", ws.join(", ")),
        ))
    }
}

fn is_compound(op: &BinOp) -> bool {
    matches!(
        op,
        BinOp::AddAssign(_)
            | BinOp::SubAssign(_)
            | BinOp::MulAssign(_)
            | BinOp::DivAssign(_)
            | BinOp::RemAssign(_)
            | BinOp::BitXorAssign(_)
            | BinOp::BitAndAssign(_)
            | BinOp::BitOrAssign(_)
            | BinOp::ShlAssign(_)
            | BinOp::ShrAssign(_)
    )
}

/// The type names a formula signature may use.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Kind {
    Real,
    Vector,
    Matrix,
}

pub fn kind_of(ty: &syn::Type) -> R<Kind> {
    if let syn::Type::Path(p) = ty {
        if let Some(id) = p.path.get_ident() {
            match id.to_string().as_str() {
                "Real" => return Ok(Kind::Real),
                "Vector" => return Ok(Kind::Vector),
                "Matrix" => return Ok(Kind::Matrix),
                _ => {}
            }
        }
    }
    err(
        ty,
        "the DSL types are `Real`, `Vector` and `Matrix` (of the scene's dimension)",
    )
}

pub fn rust_type(k: Kind, span: Span) -> TokenStream {
    match k {
        Kind::Real => quote_spanned!(span=> T),
        Kind::Vector => quote_spanned!(span=> ::sph::Vector<T, D>),
        Kind::Matrix => quote_spanned!(span=> ::sph::Matrix<T, D>),
    }
}

pub fn wgsl_type(k: Kind) -> &'static str {
    match k {
        Kind::Real => "Real",
        Kind::Vector => "VecN",
        Kind::Matrix => "MatN",
    }
}
