//! Rust emission: straight-line `let` code for every output of a [`GraspSystem`],
//! built with `quote` and formatted with `prettyplease`. Only `core` and `graspc-runtime`
//! (its `math` module for sine, cosine and multiply-adds, and the `GraspModel` trait) are
//! used, so the file builds beside the runtime alone, `no_std` included.

use std::collections::HashMap;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

use crate::errors::CodegenError;
use crate::expr::{Graph, Id, Node, OpCount};
use crate::grasp::GraspSystem;
use graspc_runtime::ContactFrame;

/// Version of the generator, written into every file.
pub const GENERATOR: &str = concat!("graspc-codegen ", env!("CARGO_PKG_VERSION"));

fn lit_f64(v: f64) -> TokenStream {
    // values in the graph are finite by construction
    let a = Literal::f64_unsuffixed(v.abs());
    if v.is_sign_negative() && v != 0.0 {
        quote!((-#a))
    } else {
        quote!(#a)
    }
}

fn lit_usize(v: usize) -> Literal {
    Literal::usize_unsuffixed(v)
}

fn ident(s: &str) -> Ident {
    Ident::new(s, Span::call_site())
}

/// How the variables of the graph are named in a function's arguments.
#[derive(Clone, Copy)]
enum Args {
    /// `phi[i]` for the n_phi entries of φ, `chart[i]` beyond.
    Phi { n_phi: usize },
    /// `phi_d[i]`, `phi_i[i]` and `chart[i]` (the fused kernel).
    Split { n_d: usize, n_phi: usize },
    /// As `Split`, then `v_d[i]` and `v_i[i]` for the direction's n_phi variables after
    /// the `n_chart` chart parameters (the directional kernel).
    Dir {
        n_d: usize,
        n_phi: usize,
        n_chart: usize,
    },
}

/// Binding power of an emitted expression: a child is parenthesised when its power is
/// below what its position needs (Rust's precedence; `a + b + c` is `(a + b) + c`, so
/// the printed expression evaluates in exactly the graph's order).
const P_SUM: u8 = 1;
const P_PRODUCT: u8 = 2;
const P_UNARY: u8 = 3;
const P_ATOM: u8 = 4;

/// Deepest expression printed inline (deeper single-use chains get a `let`): keeps the
/// nesting far from the parser's and formatter's recursion limits.
const MAX_INLINE_DEPTH: u32 = 24;

/// Straight-line code for a set of output groups over one graph: every node the
/// outputs need is computed once (common subexpressions across all groups), a node
/// used exactly once is printed inline in its user (n-ary sums and products become one
/// expression), and a negation consumed only by sums becomes a subtraction.
struct Emitter<'g> {
    g: &'g Graph,
    args: Args,
    /// Live nodes, topological order.
    live: Vec<Id>,
    /// Live nodes printed inline at their single use.
    inline: std::collections::HashSet<Id>,
    /// Names of the nodes bound by `let`.
    names: HashMap<Id, Ident>,
    /// Arguments whose sine and cosine are both live: computed together by one
    /// `math::sin_cos` (one argument reduction).
    paired: std::collections::HashSet<Id>,
    /// Live nodes already placed in a statement list (or inlined) by [`Self::stmts`].
    placed: std::collections::HashSet<Id>,
    /// The path of the `mul_add` family the sums of products are printed with: the
    /// shim `math`, or the kernel's type parameter `F` ([`kernel_fn`]).
    madd: TokenStream,
    count: OpCount,
}

impl<'g> Emitter<'g> {
    /// The operands a node's printed expression reads.
    fn operands(g: &Graph, id: Id) -> [Option<Id>; 2] {
        match g.node(id) {
            Node::Add(a, b) => match Self::sub_of(g, a, b) {
                Some((x, y)) => [Some(x), Some(y)],
                None => [Some(a), Some(b)],
            },
            Node::Mul(a, b) => [Some(a), Some(b)],
            Node::Neg(a) | Node::Sin(a) | Node::Cos(a) => [Some(a), None],
            Node::Const(_) | Node::Var(_) => [None, None],
        }
    }

    /// a + (−b) is printed a − b: the pair (minuend, subtrahend).
    fn sub_of(g: &Graph, a: Id, b: Id) -> Option<(Id, Id)> {
        match (g.node(a), g.node(b)) {
            (_, Node::Neg(nb)) => Some((a, nb)),
            (Node::Neg(na), _) => Some((b, na)),
            _ => None,
        }
    }

    fn is_leaf(g: &Graph, id: Id) -> bool {
        matches!(g.node(id), Node::Const(_) | Node::Var(_))
    }

    fn new(g: &'g Graph, args: Args, outputs: &[Id]) -> Self {
        let order = g.reachable(outputs);
        let is_output: std::collections::HashSet<Id> = outputs.iter().copied().collect();
        let mut uses: HashMap<Id, u32> = HashMap::with_capacity(order.len());
        let mut alive = std::collections::HashSet::with_capacity(order.len());
        // reverse topological order: a node's users are settled before its operands
        for &id in order.iter().rev() {
            if !(is_output.contains(&id) || uses.get(&id).copied().unwrap_or(0) > 0) {
                continue;
            }
            alive.insert(id);
            for op in Self::operands(g, id).into_iter().flatten() {
                if !Self::is_leaf(g, op) {
                    *uses.entry(op).or_default() += 1;
                }
            }
        }
        let live: Vec<Id> = order.into_iter().filter(|id| alive.contains(id)).collect();
        let mut sines = std::collections::HashSet::new();
        let mut cosines = std::collections::HashSet::new();
        for &id in &live {
            match g.node(id) {
                Node::Sin(a) => {
                    sines.insert(a);
                }
                Node::Cos(a) => {
                    cosines.insert(a);
                }
                _ => {}
            }
        }
        let paired: std::collections::HashSet<Id> = sines.intersection(&cosines).copied().collect();
        let mut inline = std::collections::HashSet::new();
        let mut depth: HashMap<Id, u32> = HashMap::new();
        for &id in &live {
            let d = 1 + Self::operands(g, id)
                .into_iter()
                .flatten()
                .filter(|op| inline.contains(op))
                .map(|op| depth[&op])
                .max()
                .unwrap_or(0);
            let trig_pair =
                matches!(g.node(id), Node::Sin(a) | Node::Cos(a) if paired.contains(&a));
            if uses.get(&id) == Some(&1)
                && !is_output.contains(&id)
                && !trig_pair
                && d <= MAX_INLINE_DEPTH
            {
                inline.insert(id);
                depth.insert(id, d);
            }
        }
        Emitter {
            g,
            args,
            live,
            inline,
            names: HashMap::new(),
            paired,
            placed: std::collections::HashSet::new(),
            madd: quote!(math),
            count: OpCount::default(),
        }
    }

    /// An operand as printed, with its binding power.
    fn operand(&self, id: Id) -> (TokenStream, u8) {
        match self.g.node(id) {
            Node::Const(b) => (lit_f64(f64::from_bits(b)), P_ATOM),
            Node::Var(i) => {
                let i = i as usize;
                let t = match self.args {
                    Args::Phi { n_phi } if i < n_phi => {
                        let i = lit_usize(i);
                        quote!(phi[#i])
                    }
                    Args::Phi { n_phi } => {
                        let i = lit_usize(i - n_phi);
                        quote!(chart[#i])
                    }
                    Args::Split { n_d, .. } if i < n_d => {
                        let i = lit_usize(i);
                        quote!(phi_d[#i])
                    }
                    Args::Split { n_d, n_phi } if i < n_phi => {
                        let i = lit_usize(i - n_d);
                        quote!(phi_i[#i])
                    }
                    Args::Split { n_phi, .. } => {
                        let i = lit_usize(i - n_phi);
                        quote!(chart[#i])
                    }
                    Args::Dir { n_d, .. } if i < n_d => {
                        let i = lit_usize(i);
                        quote!(phi_d[#i])
                    }
                    Args::Dir { n_d, n_phi, .. } if i < n_phi => {
                        let i = lit_usize(i - n_d);
                        quote!(phi_i[#i])
                    }
                    Args::Dir { n_phi, n_chart, .. } if i < n_phi + n_chart => {
                        let i = lit_usize(i - n_phi);
                        quote!(chart[#i])
                    }
                    Args::Dir {
                        n_d,
                        n_phi,
                        n_chart,
                    } if i < n_phi + n_chart + n_d => {
                        let i = lit_usize(i - n_phi - n_chart);
                        quote!(v_d[#i])
                    }
                    Args::Dir {
                        n_d,
                        n_phi,
                        n_chart,
                    } => {
                        let i = lit_usize(i - n_phi - n_chart - n_d);
                        quote!(v_i[#i])
                    }
                };
                (t, P_ATOM)
            }
            _ if self.inline.contains(&id) => self.expr(id),
            _ => {
                let n = &self.names[&id];
                (quote!(#n), P_ATOM)
            }
        }
    }

    fn child(&self, id: Id, need: u8) -> TokenStream {
        let (t, p) = self.operand(id);
        if p < need { quote!((#t)) } else { t }
    }

    /// The factors of a product printed inline at its single use (a sum then becomes one
    /// multiply-add, [`math`'s `mul_add` family](self)).
    fn inline_product(&self, id: Id) -> Option<(Id, Id)> {
        match self.g.node(id) {
            Node::Mul(p, q) if self.inline.contains(&id) => Some((p, q)),
            _ => None,
        }
    }

    /// The expression of a node (its operands named or inlined).
    fn expr(&self, id: Id) -> (TokenStream, u8) {
        let g = self.g;
        match g.node(id) {
            Node::Add(a, b) => match Self::sub_of(g, a, b) {
                Some((x, y)) => {
                    let m = &self.madd;
                    if let Some((p, q)) = self.inline_product(y) {
                        let (p, q, x) = (self.operand(p).0, self.operand(q).0, self.operand(x).0);
                        return (quote!(#m::sub_mul(#x, #p, #q)), P_ATOM);
                    }
                    if let Some((p, q)) = self.inline_product(x) {
                        let (p, q, y) = (self.operand(p).0, self.operand(q).0, self.operand(y).0);
                        return (quote!(#m::mul_sub(#p, #q, #y)), P_ATOM);
                    }
                    let (x, y) = (self.child(x, P_SUM), self.child(y, P_PRODUCT));
                    (quote!(#x - #y), P_SUM)
                }
                None => {
                    let m = &self.madd;
                    if let Some((p, q)) = self.inline_product(a) {
                        let (p, q, b) = (self.operand(p).0, self.operand(q).0, self.operand(b).0);
                        return (quote!(#m::mul_add(#p, #q, #b)), P_ATOM);
                    }
                    if let Some((p, q)) = self.inline_product(b) {
                        let (p, q, a) = (self.operand(p).0, self.operand(q).0, self.operand(a).0);
                        return (quote!(#m::add_mul(#a, #p, #q)), P_ATOM);
                    }
                    let (x, y) = (self.child(a, P_SUM), self.child(b, P_PRODUCT));
                    (quote!(#x + #y), P_SUM)
                }
            },
            Node::Mul(a, b) => {
                let (x, y) = (self.child(a, P_PRODUCT), self.child(b, P_UNARY));
                (quote!(#x * #y), P_PRODUCT)
            }
            Node::Neg(a) => {
                let x = self.child(a, P_ATOM);
                (quote!(-#x), P_UNARY)
            }
            Node::Sin(a) => {
                let (x, _) = self.operand(a);
                (quote!(math::sin(#x)), P_ATOM)
            }
            Node::Cos(a) => {
                let (x, _) = self.operand(a);
                (quote!(math::cos(#x)), P_ATOM)
            }
            Node::Const(_) | Node::Var(_) => self.operand(id),
        }
    }

    /// The live nodes among `section` that `roots` need and that are not placed yet, in
    /// depth-first post-order (each node right after its operands, the first operand's
    /// subtree first), marked placed.
    ///
    /// Emitting each output's dependencies just before the output is stored keeps the
    /// values' live ranges short: the compiler's register allocator follows the
    /// statement order, and a topological order over the whole graph (all of E's
    /// kinematics, then all Jacobian entries, then all stores) keeps thousands of values
    /// alive at once, which spill to a stack frame of many kilobytes.
    fn post_order(&mut self, roots: &[Id], section: &dyn Fn(Id) -> bool) -> Vec<Id> {
        let mut order = Vec::new();
        // (node, whether its operands are pushed)
        let mut stack: Vec<(Id, bool)> = roots.iter().rev().map(|&r| (r, false)).collect();
        while let Some((id, expanded)) = stack.pop() {
            if expanded {
                order.push(id);
                continue;
            }
            if Self::is_leaf(self.g, id) || !section(id) || !self.placed.insert(id) {
                continue;
            }
            stack.push((id, true));
            for op in Self::operands(self.g, id).into_iter().flatten().rev() {
                stack.push((op, false));
            }
        }
        order
    }

    /// `let` statements for the live nodes among `section` that `roots` need and that no
    /// earlier call placed (depth-first order, [`Self::post_order`]), counting their
    /// operations; inlined nodes are counted here too and printed at their use.
    ///
    /// `top`: the statements are at the function's top level (visible to every later
    /// section), so a sine/cosine pair may be bound here even when one of the two is
    /// used only later.
    fn stmts(&mut self, roots: &[Id], section: &dyn Fn(Id) -> bool, top: bool) -> Vec<TokenStream> {
        let mut out = Vec::new();
        let live = self.post_order(roots, section);
        for &id in &live {
            let trig = match self.g.node(id) {
                Node::Sin(a) => Some((a, Node::Cos(a), true)),
                Node::Cos(a) => Some((a, Node::Sin(a), false)),
                _ => None,
            };
            if let Some((a, partner, is_sin)) = trig
                && self.paired.contains(&a)
            {
                self.count.trig += 1;
                if self.names.contains_key(&id) {
                    // bound with its partner
                    continue;
                }
                let p = self.g.find(partner);
                let x = self.operand(a).0;
                match p {
                    Some(p) if top || section(p) => {
                        let (s, c) = (
                            ident(&format!("t{}", self.names.len())),
                            ident(&format!("t{}", self.names.len() + 1)),
                        );
                        out.push(quote!(let (#s, #c) = math::sin_cos(#x);));
                        let (sid, cid) = if is_sin { (id, p) } else { (p, id) };
                        self.names.insert(sid, s);
                        self.names.insert(cid, c);
                    }
                    _ => {
                        let n = ident(&format!("t{}", self.names.len()));
                        let f = if is_sin { quote!(sin) } else { quote!(cos) };
                        out.push(quote!(let #n = math::#f(#x);));
                        self.names.insert(id, n);
                    }
                }
                continue;
            }
            match self.g.node(id) {
                Node::Add(..) => self.count.add += 1,
                Node::Mul(..) => self.count.mul += 1,
                Node::Neg(_) => self.count.neg += 1,
                Node::Sin(_) | Node::Cos(_) => self.count.trig += 1,
                Node::Const(_) | Node::Var(_) => {}
            }
            if self.inline.contains(&id) {
                continue;
            }
            let (e, _) = self.expr(id);
            let n = ident(&format!("t{}", self.names.len()));
            out.push(quote!(let #n = #e;));
            self.names.insert(id, n);
        }
        out
    }

    /// One statement computing every live sine and cosine from one
    /// `math::sin_cos_n` call (one argument reduction per argument, the arguments in
    /// vector lanes), preceded by the statements of the arguments; the sines and
    /// cosines are marked placed and named. Empty when no trigonometric node is live.
    fn trig_batch(&mut self) -> Vec<TokenStream> {
        let mut args: Vec<Id> = Vec::new();
        for &id in &self.live {
            if let Node::Sin(a) | Node::Cos(a) = self.g.node(id)
                && !args.contains(&a)
            {
                args.push(a);
            }
        }
        if args.is_empty() {
            return Vec::new();
        }
        let mut out = self.stmts(&args, &|_| true, true);
        let (mut s_pat, mut c_pat, mut xs) = (Vec::new(), Vec::new(), Vec::new());
        for &a in &args {
            xs.push(self.operand(a).0);
            for (node, pat) in [(Node::Sin(a), &mut s_pat), (Node::Cos(a), &mut c_pat)] {
                match self.g.find(node).filter(|id| self.live.contains(id)) {
                    Some(id) if self.placed.insert(id) => {
                        let n = ident(&format!("t{}", self.names.len()));
                        pat.push(quote!(#n));
                        self.inline.remove(&id);
                        self.names.insert(id, n);
                        self.count.trig += 1;
                    }
                    _ => pat.push(quote!(_)),
                }
            }
        }
        out.push(quote!(let ([#(#s_pat),*], [#(#c_pat),*]) = math::sin_cos_n([#(#xs),*]);));
        out
    }

    /// The value of an output, as an assignment's right-hand side.
    fn value(&self, id: Id) -> TokenStream {
        self.operand(id).0
    }
}

/// Straight-line body computing `outputs`, assigning output `k` with `assign(k, value)`.
fn body(
    g: &Graph,
    n_phi: usize,
    outputs: &[Id],
    assign: &dyn Fn(usize, TokenStream) -> TokenStream,
) -> (TokenStream, OpCount) {
    let mut em = Emitter::new(g, Args::Phi { n_phi }, outputs);
    let mut stmts = Vec::new();
    for (k, &o) in outputs.iter().enumerate() {
        stmts.extend(em.stmts(&[o], &|_| true, true));
        stmts.push(assign(k, em.value(o)));
    }
    (quote!(#(#stmts)*), em.count)
}

/// The fused kernel: E (eq. 17) and, on request, the structural non-zeros of Φ_d* and
/// Φ_i* (eqs. 29, 32) in one function, every subexpression shared across the three
/// (the forward kinematics is computed once). The Jacobians are written in place into
/// dense column-major storage (entry (r, c) at `[c][r]`, nalgebra's `SMatrix` storage);
/// entries outside the
/// pattern are not touched. Statements only E needs come first, then those both
/// Jacobians share, then each Jacobian's own, each group behind its request.
fn kernel_fn(sys: &GraspSystem, chart_arg: &Ident) -> (TokenStream, OpCount) {
    let g = &sys.graph;
    let sz = sys.sizes;
    let (n_d, n_phi) = (sz.n_d(), sz.n_phi());
    // at the chart origin for spatial models (`GraspSystem::at_origin`)
    let (res, jd, ji): (Vec<Id>, Vec<Id>, Vec<Id>) = match &sys.at_origin {
        Some(o) => (
            o.residual.clone(),
            o.phi_d_star.clone(),
            o.phi_i_star.clone(),
        ),
        None => (
            sys.residual.clone(),
            sys.phi_d_star.iter().map(|&(_, _, e)| e).collect(),
            sys.phi_i_star.iter().map(|&(_, _, e)| e).collect(),
        ),
    };
    let mut outputs = res.clone();
    outputs.extend(&jd);
    outputs.extend(&ji);
    let mut em = Emitter::new(g, Args::Split { n_d, n_phi }, &outputs);
    em.madd = quote!(F);
    // which output groups (1 E, 2 Φ_d*, 4 Φ_i*) need each node
    const E: u8 = 1;
    const D: u8 = 2;
    const I: u8 = 4;
    let mut mask: HashMap<Id, u8> = HashMap::new();
    for (ids, bit) in [(&res, E), (&jd, D), (&ji, I)] {
        for &o in ids {
            *mask.entry(o).or_default() |= bit;
        }
    }
    for &id in em.live.iter().rev() {
        let m = mask.get(&id).copied().unwrap_or(0);
        for op in Emitter::operands(g, id).into_iter().flatten() {
            *mask.entry(op).or_default() |= m;
        }
    }
    let group = |id: Id| -> u8 {
        let m = mask.get(&id).copied().unwrap_or(0);
        if m & E != 0 { E } else { m }
    };
    // each output's statements just before its store (see `Emitter::post_order`)
    let mut e_stmts = em.trig_batch();
    for (k, &o) in res.iter().enumerate() {
        e_stmts.extend(em.stmts(&[o], &|id| group(id) == E, true));
        let k = lit_usize(k);
        let v = em.value(o);
        e_stmts.push(quote!(e[#k] = #v;));
    }
    let both: Vec<Id> = jd.iter().chain(&ji).copied().collect();
    let shared = em.stmts(&both, &|id| group(id) == D | I, true);
    let mut d_stmts = Vec::new();
    for (&(r, c, _), &o) in sys.phi_d_star.iter().zip(&jd) {
        d_stmts.extend(em.stmts(&[o], &|id| group(id) == D, false));
        let (r, c) = (lit_usize(r), lit_usize(c));
        let v = em.value(o);
        d_stmts.push(quote!(jd[#c][#r] = #v;));
    }
    let mut i_stmts = Vec::new();
    for (&(r, c, _), &o) in sys.phi_i_star.iter().zip(&ji) {
        i_stmts.extend(em.stmts(&[o], &|id| group(id) == I, false));
        let (r, c) = (lit_usize(r), lit_usize(c));
        let v = em.value(o);
        i_stmts.push(quote!(ji[#c][#r] = #v;));
    }
    debug_assert_eq!(em.placed.len(), em.live.len(), "every live node is emitted");
    let count = em.count;
    let doc = format!(
        " The fused kernel: E(φ) (paper eq. 17) into `e` and, when `jd` / `ji` are given, the \
         structural non-zeros of Φ_d* = ∂E/∂φ_d and Φ_i* = ∂E/∂φ_i (eqs. 29, 32), in place in \
         dense column-major storage (entry (r, c) at `jd[c][r]`, the layout of nalgebra's \
         `SMatrix` storage; the pattern of \
         `PHI_D_STAR_ROWS`/`PHI_D_STAR_COLS` and `PHI_I_STAR_ROWS`/`PHI_I_STAR_COLS`); the \
         other entries are not written, so storage zeroed once stays a valid dense Jacobian. \
         Every subexpression is computed once for all three outputs. In std builds for \
         x86-64 without `fma` enabled at compile time, a copy compiled for AVX2 + FMA runs \
         when the CPU has both (each sum of a single-use product then one fused \
         multiply-add, so the results differ from the portable copy's by rounding). {}",
        count_doc(&count)
    );
    let phi_i_arg = if res
        .iter()
        .chain(&jd)
        .chain(&ji)
        .any(|&o| (n_d..n_phi).any(|v| g.depends_on(o, v as u32)))
    {
        ident("phi_i")
    } else {
        ident("_phi_i")
    };
    // Spatial models: the body is E and Φ* at the chart origin ω = 0, where the runtime
    // evaluates Jacobians (it re-centres first); any other φ takes the general functions.
    let (guard, general, origin_doc) = match &sys.at_origin {
        Some(o) => {
            let [a, b, c] = o.omega.map(lit_usize);
            (
                quote! {
                    if phi_d[#a] != 0.0 || phi_d[#b] != 0.0 || phi_d[#c] != 0.0 {
                        kernel_general(phi_d, phi_i, chart, e, jd, ji);
                        return;
                    }
                },
                quote! {
                    /// E, Φ_d* and Φ_i* at any φ (the rotation coordinates ω ≠ 0 included),
                    /// written like `kernel`'s: the separate functions `residual`,
                    /// `phi_d_star` and `phi_i_star`, their non-zeros scattered into the
                    /// pattern's entries.
                    pub fn kernel_general(
                        phi_d: &[f64; N_D],
                        phi_i: &[f64; N_I],
                        chart: &ChartParams,
                        e: &mut [f64; N_D],
                        jd: Option<&mut [[f64; N_D]; N_D]>,
                        ji: Option<&mut [[f64; N_D]; N_I]>,
                    ) {
                        let phi = phi_of(phi_d, phi_i);
                        residual(&phi, chart, e);
                        if let Some(jd) = jd {
                            let mut nz = [0.0; PHI_D_STAR_NNZ];
                            phi_d_star(&phi, chart, &mut nz);
                            for (k, v) in nz.iter().enumerate() {
                                let (r, c) = (PHI_D_STAR_ROWS[k] as usize, PHI_D_STAR_COLS[k] as usize);
                                jd[c][r] = *v;
                            }
                        }
                        if let Some(ji) = ji {
                            let mut nz = [0.0; PHI_I_STAR_NNZ];
                            phi_i_star(&phi, chart, &mut nz);
                            for (k, v) in nz.iter().enumerate() {
                                let (r, c) = (PHI_I_STAR_ROWS[k] as usize, PHI_I_STAR_COLS[k] as usize);
                                ji[c][r] = *v;
                            }
                        }
                    }
                },
                " At the chart origin (the rotation coordinates ω = u[3..6] all 0, where the                  runtime evaluates Jacobians: it re-centres the chart first) the code is E and                  Φ* with ω replaced by 0 after the differentiation, R(ω) = I and its                  derivatives constants; any other φ is passed to `kernel_general`.",
            )
        }
        None => (quote!(), quote!(), ""),
    };
    let doc = format!("{doc}{origin_doc}");
    // The body is generic over the multiply-add (`math::MulAdd`): builds for x86-64
    // without `fma` enabled at compile time also compile it for AVX2 + FMA and choose
    // that copy at run time when `math::fused_available()` (std's detection, cached;
    // false without std or with the runtime's `libm` feature).
    let f = quote! {
        #[doc = #doc]
        pub fn kernel(
            phi_d: &[f64; N_D],
            phi_i: &[f64; N_I],
            chart: &ChartParams,
            e: &mut [f64; N_D],
            jd: Option<&mut [[f64; N_D]; N_D]>,
            ji: Option<&mut [[f64; N_D]; N_I]>,
        ) {
            #guard
            #[cfg(all(target_arch = "x86_64", not(target_feature = "fma")))]
            if math::fused_available() {
                // SAFETY: the CPU has the two features `kernel_fma` is compiled for
                unsafe { kernel_fma(phi_d, phi_i, chart, e, jd, ji) };
                return;
            }
            kernel_portable(phi_d, phi_i, chart, e, jd, ji);
        }
        /// `kernel` without the run-time choice: the code every target runs (a multiply-add
        /// fused only where the build enables FMA), bit for bit the separate functions'
        /// arithmetic in such builds.
        pub fn kernel_portable(
            phi_d: &[f64; N_D],
            phi_i: &[f64; N_I],
            chart: &ChartParams,
            e: &mut [f64; N_D],
            jd: Option<&mut [[f64; N_D]; N_D]>,
            ji: Option<&mut [[f64; N_D]; N_I]>,
        ) {
            #guard
            kernel_body::<math::Plain>(phi_d, phi_i, chart, e, jd, ji);
        }
        #general
        /// `kernel` compiled for AVX2 + FMA, every sum of a single-use product one fused
        /// multiply-add.
        ///
        /// # Safety
        ///
        /// The CPU must have AVX2 and FMA.
        #[cfg(all(target_arch = "x86_64", not(target_feature = "fma")))]
        #[target_feature(enable = "avx2,fma")]
        unsafe fn kernel_fma(
            phi_d: &[f64; N_D],
            phi_i: &[f64; N_I],
            chart: &ChartParams,
            e: &mut [f64; N_D],
            jd: Option<&mut [[f64; N_D]; N_D]>,
            ji: Option<&mut [[f64; N_D]; N_I]>,
        ) {
            kernel_body::<math::Fused>(phi_d, phi_i, chart, e, jd, ji);
        }
        /// The body of `kernel`, its multiply-adds by `F`.
        #[inline(always)]
        fn kernel_body<F: math::MulAdd>(
            phi_d: &[f64; N_D],
            #phi_i_arg: &[f64; N_I],
            #chart_arg: &ChartParams,
            e: &mut [f64; N_D],
            jd: Option<&mut [[f64; N_D]; N_D]>,
            ji: Option<&mut [[f64; N_D]; N_I]>,
        ) {
            #(#e_stmts)*
            if jd.is_none() && ji.is_none() {
                return;
            }
            #(#shared)*
            if let Some(jd) = jd {
                #(#d_stmts)*
            }
            if let Some(ji) = ji {
                #(#i_stmts)*
            }
        }
    };
    (f, count)
}

/// The directional kernel: DΦ_d*[v] and DΦ_i*[v], the exact derivatives of Φ_d* and
/// Φ_i* (eqs. 29, 32) along a direction v = (v_d, v_i) of φ, on their structural
/// non-zeros ([`GraspSystem::directional`]), written in place like the fused kernel's
/// Jacobians. One straight-line body, every subexpression shared by both outputs.
/// Returns the code, the count of `kernel_directional` (at the chart origin for spatial
/// models) and, for spatial models, that of `kernel_directional_general`.
fn kernel_directional_fn(
    sys: &GraspSystem,
    chart_arg: &Ident,
) -> (TokenStream, OpCount, Option<OpCount>) {
    let dir = sys.directional_at_origin();
    let g = &dir.graph;
    let sz = sys.sizes;
    let (n_d, n_phi, n_chart) = (sz.n_d(), sz.n_phi(), sys.chart_len());
    let general: (Vec<Id>, Vec<Id>) = (
        dir.phi_d_star.iter().map(|&(_, _, e)| e).collect(),
        dir.phi_i_star.iter().map(|&(_, _, e)| e).collect(),
    );
    // the statements of one body (its outputs on Φ*'s pattern), its count, and the
    // arguments' names (`_x`: an argument no output reads, no unused-variable warning)
    let body = |(jd, ji): &(Vec<Id>, Vec<Id>), chart_arg: &Ident, madd: TokenStream| {
        let mut outputs = jd.clone();
        outputs.extend(ji);
        let mut em = Emitter::new(
            g,
            Args::Dir {
                n_d,
                n_phi,
                n_chart,
            },
            &outputs,
        );
        em.madd = madd;
        let mut stmts = em.trig_batch();
        let stores = (dir
            .phi_d_star
            .iter()
            .zip(jd)
            .map(|(&(r, c, _), &o)| (r, c, o, quote!(djd))))
        .chain(
            dir.phi_i_star
                .iter()
                .zip(ji)
                .map(|(&(r, c, _), &o)| (r, c, o, quote!(dji))),
        );
        for (r, c, o, dst) in stores {
            stmts.extend(em.stmts(&[o], &|_| true, true));
            let (r, c) = (lit_usize(r), lit_usize(c));
            let v = em.value(o);
            stmts.push(quote!(#dst[#c][#r] = #v;));
        }
        let uses = |range: std::ops::Range<usize>| {
            outputs
                .iter()
                .any(|&o| range.clone().any(|v| g.depends_on(o, v as u32)))
        };
        let arg = |name: &str, range: std::ops::Range<usize>| {
            if uses(range) {
                ident(name)
            } else {
                ident(&format!("_{name}"))
            }
        };
        let base = n_phi + n_chart;
        let chart_arg = if uses(n_phi..base) {
            chart_arg.clone()
        } else {
            ident("_chart")
        };
        let args = [
            arg("phi_d", 0..n_d),
            arg("phi_i", n_d..n_phi),
            chart_arg,
            arg("v_d", base..base + n_d),
            arg("v_i", base + n_d..base + n_phi),
        ];
        (quote!(#(#stmts)*), em.count, args)
    };
    // `name` with its generics, if any
    let signature = |vis: TokenStream, name: TokenStream, [pd, pi, ch, vd, vi]: &[Ident; 5]| {
        quote! {
            #vis fn #name(
                #pd: &[f64; N_D],
                #pi: &[f64; N_I],
                #ch: &ChartParams,
                #vd: &[f64; N_D],
                #vi: &[f64; N_I],
                djd: &mut [[f64; N_D]; N_D],
                dji: &mut [[f64; N_D]; N_I],
            )
        }
    };
    let what = "The directional kernel: the exact derivatives DΦ_d*[v] = d/dt Φ_d*(φ + t v) and \
         DΦ_i*[v] = d/dt Φ_i*(φ + t v) at t = 0 (Φ* of eqs. 29, 32; the chart held fixed) \
         along the direction v = (`v_d`, `v_i`) of φ = (`phi_d`, `phi_i`), on Φ*'s \
         structural non-zeros, in place in dense column-major storage like `kernel`'s \
         Jacobians (entry (r, c) at `djd[c][r]`; the other entries are not written). The \
         outer loop evaluates it along the tangent (−Φ_i e_k, e_k) (eq. 34) for the exact \
         derivative of C_g (eqs. 33, 36).";
    // the body (at the chart origin for spatial models) is generic over the multiply-add,
    // compiled twice like `kernel`'s: portable, and for AVX2 + FMA chosen at run time
    let (stmts, count, args) = body(
        dir.at_origin.as_ref().unwrap_or(&general),
        chart_arg,
        quote!(F),
    );
    // the wrapper passes every argument on
    let [pd, pi, ch, vd, vi] = ["phi_d", "phi_i", "chart", "v_d", "v_i"].map(ident);
    let all = [pd.clone(), pi.clone(), ch.clone(), vd.clone(), vi.clone()];
    let sig = signature(quote!(pub), quote!(kernel_directional), &all);
    let fma_sig = signature(quote!(unsafe), quote!(kernel_directional_fma), &all);
    let body_sig = signature(
        quote!(),
        quote!(kernel_directional_body<F: math::MulAdd>),
        &args,
    );
    let body_fn = quote! {
        /// The body of `kernel_directional`, its multiply-adds by `F`.
        #[inline(always)]
        #body_sig {
            #stmts
        }
    };
    let mut general_count = None;
    let (guard, general_fn, origin_doc) = match &sys.at_origin {
        // spatial: any φ away from the chart origin by the general body
        Some(o) => {
            let [a, b, c] = o.omega.map(lit_usize);
            let (g_stmts, g_count, g_args) = body(&general, chart_arg, quote!(math));
            general_count = Some(g_count);
            let gname = ident("kernel_directional_general");
            let gsig = signature(quote!(pub), quote!(#gname), &g_args);
            let gdoc = format!(
                " `kernel_directional` at any φ (the rotation coordinates ω ≠ 0 included). {}",
                count_doc(&g_count)
            );
            (
                quote! {
                    if #pd[#a] != 0.0 || #pd[#b] != 0.0 || #pd[#c] != 0.0 {
                        #gname(#pd, #pi, #ch, #vd, #vi, djd, dji);
                        return;
                    }
                },
                quote! {
                    #[doc = #gdoc]
                    #gsig {
                        #g_stmts
                    }
                },
                " At the chart origin (the rotation coordinates ω = u[3..6] all 0, where the \
                 outer loop evaluates it: its equilibria are re-centred) the code is DΦ* with \
                 ω replaced by 0 after the differentiation; any other φ is passed to \
                 `kernel_directional_general`. At the origin:",
            )
        }
        None => (quote!(), quote!(), ""),
    };
    let doc = format!(
        " {what} In std builds for x86-64 without `fma` enabled at compile time, a copy \
         compiled for AVX2 + FMA runs when the CPU has both, as `kernel`'s.{origin_doc} {}",
        count_doc(&count)
    );
    let f = quote! {
        #[doc = #doc]
        #sig {
            #guard
            #[cfg(all(target_arch = "x86_64", not(target_feature = "fma")))]
            if math::fused_available() {
                // SAFETY: the CPU has the two features `kernel_directional_fma` is compiled for
                unsafe { kernel_directional_fma(#pd, #pi, #ch, #vd, #vi, djd, dji) };
                return;
            }
            kernel_directional_body::<math::Plain>(#pd, #pi, #ch, #vd, #vi, djd, dji);
        }
        /// `kernel_directional` compiled for AVX2 + FMA, every sum of a single-use product
        /// one fused multiply-add.
        ///
        /// # Safety
        ///
        /// The CPU must have AVX2 and FMA.
        #[cfg(all(target_arch = "x86_64", not(target_feature = "fma")))]
        #[target_feature(enable = "avx2,fma")]
        #fma_sig {
            kernel_directional_body::<math::Fused>(#pd, #pi, #ch, #vd, #vi, djd, dji);
        }
        #body_fn
        #general_fn
    };
    (f, count, general_count)
}

fn count_doc(c: &OpCount) -> String {
    format!(
        "{} operations ({} add, {} mul, {} neg, {} sin/cos).",
        c.total(),
        c.add,
        c.mul,
        c.neg,
        c.trig
    )
}

fn f64_array(v: &[f64]) -> TokenStream {
    let items = v.iter().map(|&x| lit_f64(x));
    quote!([#(#items),*])
}

fn str_array(v: &[String]) -> TokenStream {
    quote!([#(#v),*])
}

/// The name of a model's type in its generated file ([`crate::names::type_name`]).
pub fn type_name(model: &str) -> String {
    crate::names::type_name(model)
}

/// The model type of a generated file: a zero-sized struct implementing
/// `graspc_runtime::GraspModel` with fixed sizes over the file's functions and constants,
/// so that the file and the `graspc-runtime` crate are a complete embedded model.
fn model_impl(model: &str, unilateral: &TokenStream) -> TokenStream {
    let ty = ident(&type_name(model));
    let doc = format!(
        " The model `{model}` for the solvers of `graspc-runtime`: fixed sizes, no heap allocation."
    );
    let frame_len = lit_usize(ContactFrame::LEN);
    quote! {
        #[doc = #doc]
        #[derive(Debug, Clone, Copy, Default)]
        pub struct #ty;

        impl graspc_runtime::GraspModel for #ty {
            type D = graspc_runtime::nalgebra::Const<N_D>;
            type I = graspc_runtime::nalgebra::Const<N_I>;
            type U = graspc_runtime::nalgebra::Const<N_U>;
            fn name(&self) -> &str {
                NAME
            }
            fn dims(&self) -> graspc_runtime::Dims {
                graspc_runtime::Dims { n_u: N_U, n_c: N_C, n_q: N_Q, n_s: N_S }
            }
            fn dim_d(&self) -> Self::D {
                graspc_runtime::nalgebra::Const
            }
            fn dim_i(&self) -> Self::I {
                graspc_runtime::nalgebra::Const
            }
            fn dim_u(&self) -> Self::U {
                graspc_runtime::nalgebra::Const
            }
            fn chart_len(&self) -> usize {
                N_CHART
            }
            fn initial_chart(&self, out: &mut [f64]) {
                out.copy_from_slice(&CHART0);
            }
            fn residual(
                &self,
                chart: &graspc_runtime::Chart,
                phi_d: &graspc_runtime::nalgebra::OVector<f64, Self::D>,
                phi_i: &graspc_runtime::nalgebra::OVector<f64, Self::I>,
                out: &mut graspc_runtime::nalgebra::OVector<f64, Self::D>,
            ) {
                self.evaluate(chart, phi_d, phi_i, out, None);
            }
            fn jacobians(
                &self,
                chart: &graspc_runtime::Chart,
                phi_d: &graspc_runtime::nalgebra::OVector<f64, Self::D>,
                phi_i: &graspc_runtime::nalgebra::OVector<f64, Self::I>,
                jac_d: &mut graspc_runtime::nalgebra::OMatrix<f64, Self::D, Self::D>,
                jac_i: &mut graspc_runtime::nalgebra::OMatrix<f64, Self::D, Self::I>,
            ) {
                // the dense contract: every entry, structural zeros too
                jac_d.fill(0.0);
                jac_i.fill(0.0);
                let mut e = [0.0; N_D];
                kernel(
                    &phi_d.data.0[0],
                    &phi_i.data.0[0],
                    chart.params(),
                    &mut e,
                    Some(&mut jac_d.data.0),
                    Some(&mut jac_i.data.0),
                );
            }
            fn jacobian_pattern(&self) -> Option<graspc_runtime::JacobianPattern<'_>> {
                Some(graspc_runtime::JacobianPattern {
                    d_rows: &PHI_D_STAR_ROWS,
                    d_cols: &PHI_D_STAR_COLS,
                    i_rows: &PHI_I_STAR_ROWS,
                    i_cols: &PHI_I_STAR_COLS,
                })
            }
            fn evaluate(
                &self,
                chart: &graspc_runtime::Chart,
                phi_d: &graspc_runtime::nalgebra::OVector<f64, Self::D>,
                phi_i: &graspc_runtime::nalgebra::OVector<f64, Self::I>,
                e: &mut graspc_runtime::nalgebra::OVector<f64, Self::D>,
                jac: Option<graspc_runtime::JacobiansMut<'_, Self::D, Self::I>>,
            ) {
                // a vector's storage is `[[f64; N_D]; 1]`, a matrix's `[[f64; N_D]; C]`
                // (column-major): the kernel's fixed-size arrays
                let (jd, ji) = match jac {
                    Some((d, i)) => (Some(&mut d.data.0), Some(&mut i.data.0)),
                    None => (None, None),
                };
                kernel(&phi_d.data.0[0], &phi_i.data.0[0], chart.params(), &mut e.data.0[0], jd, ji);
            }
            fn jacobians_directional(
                &self,
                chart: &graspc_runtime::Chart,
                phi_d: &graspc_runtime::nalgebra::OVector<f64, Self::D>,
                phi_i: &graspc_runtime::nalgebra::OVector<f64, Self::I>,
                v_d: &graspc_runtime::nalgebra::OVector<f64, Self::D>,
                v_i: &graspc_runtime::nalgebra::OVector<f64, Self::I>,
                djac_d: &mut graspc_runtime::nalgebra::OMatrix<f64, Self::D, Self::D>,
                djac_i: &mut graspc_runtime::nalgebra::OMatrix<f64, Self::D, Self::I>,
            ) -> bool {
                kernel_directional(
                    &phi_d.data.0[0],
                    &phi_i.data.0[0],
                    chart.params(),
                    &v_d.data.0[0],
                    &v_i.data.0[0],
                    &mut djac_d.data.0,
                    &mut djac_i.data.0,
                );
                true
            }
            fn residual_scale(&self) -> &[f64] {
                &RESIDUAL_SCALE
            }
            fn variable_scale(&self) -> &[f64] {
                &VARIABLE_SCALE
            }
            fn initial_phi_d(&self, out: &mut graspc_runtime::nalgebra::OVector<f64, Self::D>) {
                let out = &mut out.data.0[0];
                *out = [0.0; N_D];
                out[..N_U].copy_from_slice(&U0);
            }
            fn kq0(&self) -> &[f64] {
                &KQ0
            }
            fn kq_min(&self) -> &[f64] {
                &KQ_MIN
            }
            fn kq_max(&self) -> &[f64] {
                &KQ_MAX
            }
            fn sigma_bounds(&self) -> Option<(&[f64], &[f64])> {
                match &SIGMA_BOUNDS {
                    Some((lo, hi)) => Some((&lo[..], &hi[..])),
                    None => None,
                }
            }
            fn u_is_angle(&self) -> &[bool] {
                &U_IS_ANGLE
            }
            fn variable_name(&self, i: usize) -> &str {
                PHI_NAMES.get(i).copied().unwrap_or("")
            }
            fn grasp_centre(
                &self,
                chart: &graspc_runtime::Chart,
                phi_d: &graspc_runtime::nalgebra::OVector<f64, Self::D>,
                phi_i: &graspc_runtime::nalgebra::OVector<f64, Self::I>,
            ) -> Option<[f64; 3]> {
                let phi = phi_of(&phi_d.data.0[0], &phi_i.data.0[0]);
                let mut frames = [[0.0; #frame_len]; N_CONTACTS];
                contact_frames(&phi, chart.params(), &mut frames);
                graspc_runtime::model::contact_centre(frames.iter().map(|f| &f[..]))
            }
            fn n_contacts(&self) -> usize {
                N_CONTACTS
            }
            fn contact(&self, i: usize) -> Option<graspc_runtime::ContactSpec<'_>> {
                if i >= N_CONTACTS {
                    return None;
                }
                let offset = CONTACT_OFFSETS[i];
                let end = if i + 1 < N_CONTACTS { CONTACT_OFFSETS[i + 1] } else { N_C };
                Some(graspc_runtime::ContactSpec {
                    name: CONTACT_NAMES[i],
                    kind: graspc_runtime::ContactKind::from_code(CONTACT_TYPES[i])?,
                    offset,
                    directions: &CONTACT_DIRECTIONS[offset..end],
                    normal: CONTACT_NORMALS[i],
                    friction: CONTACT_FRICTION[i],
                    torsional_friction: CONTACT_TORSIONAL_FRICTION[i],
                    min_normal_force: CONTACT_MIN_NORMAL_FORCE[i],
                })
            }
            #unilateral
        }
    }
}

/// The [`GraspModel`] methods of a model with unilateral contacts (nothing for a model
/// without: its file stays as it was before unilateral contacts existed).
///
/// [`GraspModel`]: https://docs.rs/graspc-runtime
fn soft_and_locked_items(m: &crate::Model) -> TokenStream {
    let mut t = TokenStream::new();
    if !m.synergy_compliance.is_empty() {
        let c = f64_array(&m.synergy_compliance);
        t.extend(quote! {
            /// Soft synergies: the compliance c_σ = 1/k_σ of every synergy, rad/(N·mm). The
            /// input σ is the commanded reference; the actual synergy is z = σ − c_σ ⊙ η.
            pub const SYNERGY_COMPLIANCE: [f64; N_S] = #c;
        });
    }
    if m.any_locked() {
        let l = m.locked.iter();
        t.extend(quote! {
            /// Locked joints (infinite stiffness, q equal to its reference S z; their k_q
            /// has no effect), q order.
            pub const LOCKED_JOINTS: [bool; N_Q] = [#(#l),*];
        });
    }
    t
}

/// The [`GraspModel`] methods of a model with soft synergies or locked joints (none
/// without: its file stays as it was before they existed).
///
/// [`GraspModel`]: https://docs.rs/graspc-runtime
fn soft_and_locked_impl(m: &crate::Model) -> TokenStream {
    let mut t = TokenStream::new();
    if !m.synergy_compliance.is_empty() {
        t.extend(quote! {
            fn synergy_compliance(&self) -> &[f64] {
                &SYNERGY_COMPLIANCE
            }
        });
    }
    if m.any_locked() {
        t.extend(quote! {
            fn locked(&self) -> &[bool] {
                &LOCKED_JOINTS
            }
        });
    }
    t
}

fn unilateral_impl(n_uni: usize) -> TokenStream {
    if n_uni == 0 {
        return TokenStream::new();
    }
    quote! {
        fn n_unilateral(&self) -> usize {
            N_UNILATERAL
        }
        fn unilateral(&self, i: usize) -> Option<graspc_runtime::UnilateralSpec> {
            let j = UNILATERAL_CONTACTS.iter().position(|&c| c == i)?;
            Some(graspc_runtime::UnilateralSpec {
                index: j,
                gap: UNILATERAL_GAP[j],
                normal_stiffness: UNILATERAL_NORMAL_STIFFNESS[j],
            })
        }
        fn penetrations(
            &self,
            chart: &graspc_runtime::Chart,
            phi_d: &graspc_runtime::nalgebra::OVector<f64, Self::D>,
            phi_i: &graspc_runtime::nalgebra::OVector<f64, Self::I>,
            out: &mut [f64; graspc_runtime::chart::MAX_UNILATERAL],
        ) {
            let phi = phi_of(&phi_d.data.0[0], &phi_i.data.0[0]);
            let mut o = [0.0; N_UNILATERAL];
            penetration(&phi, chart.params(), &mut o);
            for (d, s) in out.iter_mut().zip(o) {
                *d = s;
            }
        }
    }
}

/// Generate the Rust source of a model (deterministic: same model, same bytes).
pub fn emit(sys: &GraspSystem) -> Result<String, CodegenError> {
    let g = &sys.graph;
    let frame_len = lit_usize(ContactFrame::LEN);
    let sz = sys.sizes;
    let m = &sys.model;
    let (n_u, n_c, n_q, n_s) = (
        lit_usize(sz.n_u),
        lit_usize(sz.n_c),
        lit_usize(sz.n_q),
        lit_usize(sz.n_s),
    );
    let n_d = lit_usize(sz.n_d());
    let n_i = lit_usize(sz.n_i());
    let n_phi = lit_usize(sz.n_phi());
    let n_k = lit_usize(m.contacts.len());
    let name = &m.name;
    let planar = m.kind == crate::model::Kind::Planar;
    let np = sz.n_phi();
    let n_chart = lit_usize(sys.chart_len());
    // planar models without unilateral contacts read no chart parameter
    let chart_arg = if sys.chart_len() == 0 {
        ident("_chart")
    } else {
        ident("chart")
    };
    let mut counts: Vec<(String, OpCount)> = Vec::new();
    let mut fns = Vec::new();

    fns.push(quote! {
        /// φ = [φ_d, φ_i], the argument of the separate functions.
        pub fn phi_of(phi_d: &[f64; N_D], phi_i: &[f64; N_I]) -> [f64; N_PHI] {
            let mut phi = [0.0; N_PHI];
            phi[..N_D].copy_from_slice(phi_d);
            phi[N_D..].copy_from_slice(phi_i);
            phi
        }
    });

    // residual
    let (b, c) = body(g, np, &sys.residual, &|k, v| {
        let k = lit_usize(k);
        quote!(out[#k] = #v;)
    });
    let doc = format!(
        " E(φ), paper eq. (17), rows [w + ᵛG f; τ − Jᵀ f; f − K_c p_oh; τ − K_q (S σ − q); η − Sᵀ τ]. {}",
        count_doc(&c)
    );
    counts.push(("residual".into(), c));
    fns.push(quote! {
        #[doc = #doc]
        pub fn residual(phi: &[f64; N_PHI], #chart_arg: &ChartParams, out: &mut [f64; N_D]) {
            #b
        }
    });

    // the fused kernel
    let (kf, kc) = kernel_fn(sys, &chart_arg);
    counts.push(("kernel".into(), kc));
    fns.push(kf);

    // the directional kernel
    let (kf, kc, gc) = kernel_directional_fn(sys, &chart_arg);
    counts.push(("kernel_directional".into(), kc));
    if let Some(gc) = gc {
        counts.push(("kernel_directional_general".into(), gc));
    }
    fns.push(kf);

    // Φ_d*, Φ_i*
    for (fname, nz, what, cols) in [
        (
            "phi_d_star",
            &sys.phi_d_star,
            "Φ_d* = ∂E/∂φ_d (eqs. 29, 32)",
            "φ_d",
        ),
        (
            "phi_i_star",
            &sys.phi_i_star,
            "Φ_i* = ∂E/∂φ_i (eqs. 29, 32)",
            "φ_i",
        ),
    ] {
        let exprs: Vec<Id> = nz.iter().map(|&(_, _, e)| e).collect();
        let (b, c) = body(g, np, &exprs, &|k, v| {
            let k = lit_usize(k);
            quote!(out[#k] = #v;)
        });
        let upper = fname.to_uppercase();
        let nnz_c = ident(&format!("{upper}_NNZ"));
        let rows_c = ident(&format!("{upper}_ROWS"));
        let cols_c = ident(&format!("{upper}_COLS"));
        let nnz = lit_usize(nz.len());
        let rows = nz
            .iter()
            .map(|&(r, _, _)| Literal::u16_unsuffixed(r as u16));
        let colsv = nz
            .iter()
            .map(|&(_, c, _)| Literal::u16_unsuffixed(c as u16));
        let fdoc = format!(
            " {what}: the structural non-zeros, row-major, at `({rows_c}[k], {cols_c}[k])`. {}",
            count_doc(&c)
        );
        let nnz_doc = format!(" Number of structural non-zeros of {what}.");
        let rows_doc = format!(" Row (in E) of each non-zero of {what}.");
        let cols_doc = format!(" Column (in {cols}) of each non-zero of {what}.");
        let f = ident(fname);
        counts.push((fname.into(), c));
        fns.push(quote! {
            #[doc = #nnz_doc]
            pub const #nnz_c: usize = #nnz;
            #[doc = #rows_doc]
            pub const #rows_c: [u16; #nnz_c] = [#(#rows),*];
            #[doc = #cols_doc]
            pub const #cols_c: [u16; #nnz_c] = [#(#colsv),*];
            #[doc = #fdoc]
            pub fn #f(phi: &[f64; N_PHI], #chart_arg: &ChartParams, out: &mut [f64; #nnz_c]) {
                #b
            }
        });
    }

    // named blocks
    for blk in &sys.blocks {
        let cols = blk.cols;
        let (b, c) = body(g, np, &blk.entries, &|k, v| {
            let (r, cc) = (lit_usize(k / cols), lit_usize(k % cols));
            quote!(out[#r][#cc] = #v;)
        });
        let doc = format!(" {}. {}", blk.doc, count_doc(&c));
        let f = ident(&format!("block_{}", blk.name));
        let (r, cc) = (lit_usize(blk.rows), lit_usize(blk.cols));
        counts.push((format!("block_{}", blk.name), c));
        fns.push(quote! {
            #[doc = #doc]
            pub fn #f(phi: &[f64; N_PHI], #chart_arg: &ChartParams, out: &mut [[f64; #cc]; #r]) {
                #b
            }
        });
    }

    // contact frames
    let (b, c) = body(g, np, &sys.frames, &|k, v| {
        let (ci, e) = (
            lit_usize(k / ContactFrame::LEN),
            lit_usize(k % ContactFrame::LEN),
        );
        quote!(out[#ci][#e] = #v;)
    });
    let doc = format!(
        " Contact frames in {{A}}: per contact, {{H_i}} then {{O_i}}, each position (mm, 3) then rotation (row-major, 9). {}",
        count_doc(&c)
    );
    counts.push(("contact_frames".into(), c));
    fns.push(quote! {
        #[doc = #doc]
        pub fn contact_frames(phi: &[f64; N_PHI], #chart_arg: &ChartParams, out: &mut [[f64; #frame_len]; N_CONTACTS]) {
            #b
        }
    });

    let phi_names = str_array(&sys.names);
    let units: Vec<String> = sys.units.iter().map(|s| s.to_string()).collect();
    let phi_units = str_array(&units);
    let contact_names: Vec<String> = m.contacts.iter().map(|c| c.name.clone()).collect();
    let contact_names = str_array(&contact_names);
    let joint_names = str_array(&m.joints);
    let syn_names = str_array(&m.synergies);
    let residual_scale = f64_array(&sys.residual_scale);
    let variable_scale = f64_array(&sys.variable_scale);
    let u0 = f64_array(&sys.u0);
    let chart0 = f64_array(&sys.chart0);
    let q0 = f64_array(&m.q0);
    let kq0 = f64_array(&m.kq0);
    let kq_min = f64_array(&m.kq_min);
    let kq_max = f64_array(&m.kq_max);
    let s_rows = m.s.iter().map(|r| f64_array(r));
    let u_is_angle: Vec<bool> = (0..sz.n_u).map(|i| m.kind.u_is_angle(i)).collect();
    let sigma_bounds = match &m.sigma_bounds {
        Some((lo, hi)) => {
            let (lo, hi) = (f64_array(lo), f64_array(hi));
            quote!(Some((#lo, #hi)))
        }
        None => quote!(None),
    };
    let object_frames = sys.object_frames.iter().map(|p| {
        let mut v = p.p.to_vec();
        v.extend(p.r.0.iter().flatten());
        f64_array(&v)
    });
    let length_scale = lit_f64(sys.length_scale);
    let description = &m.description;
    let n_uni = sys.unilateral.len();
    let mut extra_impl = unilateral_impl(n_uni);
    extra_impl.extend(soft_and_locked_impl(m));
    let model_impl = model_impl(&m.name, &extra_impl);
    let soft_items = soft_and_locked_items(m);
    let unilateral_items = if n_uni == 0 {
        TokenStream::new()
    } else {
        let n = lit_usize(n_uni);
        let contacts = sys.unilateral.iter().map(|u| lit_usize(u.contact));
        let gaps = f64_array(&sys.unilateral.iter().map(|u| u.gap).collect::<Vec<_>>());
        let kn = f64_array(
            &sys.unilateral
                .iter()
                .map(|u| u.normal_stiffness)
                .collect::<Vec<_>>(),
        );
        let (b, c) = body(g, np, &sys.penetration, &|k, v| {
            let k = lit_usize(k);
            quote!(out[#k] = #v;)
        });
        let doc = format!(
            " Per unilateral contact: its penetration δ = nᵀ p_oh,lin − g, mm (docs/design.md, \
             \"Unilateral contacts\"; > 0 where the contact would overlap the object). {}",
            count_doc(&c)
        );
        counts.push(("penetration".into(), c));
        quote! {
            /// Unilateral contacts (`unilateral = true`): their states a_j ∈ {0, 1} (1 closed)
            /// are the last N_UNILATERAL chart parameters, after R_ref.
            pub const N_UNILATERAL: usize = #n;
            /// Index (file order) of each unilateral contact.
            pub const UNILATERAL_CONTACTS: [usize; N_UNILATERAL] = [#(#contacts),*];
            /// Initial gap g of each unilateral contact along its normal, mm.
            pub const UNILATERAL_GAP: [f64; N_UNILATERAL] = #gaps;
            /// Normal stiffness nᵀ K_c n of each unilateral contact, N/mm.
            pub const UNILATERAL_NORMAL_STIFFNESS: [f64; N_UNILATERAL] = #kn;
            #[doc = #doc]
            pub fn penetration(phi: &[f64; N_PHI], chart: &ChartParams, out: &mut [f64; N_UNILATERAL]) {
                #b
            }
        }
    };
    let chart_doc = if n_uni == 0 {
        quote! {
            /// Chart parameters: the reference orientation R_ref of the object (rows of a
            /// rotation matrix in {A}, row-major) that every function takes beside φ; the
            /// object's rotation is R = R(ω) R_ref with ω = u[3..6] (see `docs/model-format.md`).
            /// 9 for spatial models, 0 for planar ones.
        }
    } else {
        quote! {
            /// Chart parameters that every function takes beside φ: the reference orientation
            /// R_ref of the object (rows of a rotation matrix in {A}, row-major; 9 for spatial
            /// models, none for planar ones; R = R(ω) R_ref with ω = u[3..6]), then the state
            /// a_j ∈ {0, 1} of each unilateral contact (1 closed: row f − a K_c (p_oh − g n̂)
            /// of E; see `docs/model-format.md`).
        }
    };
    let chart0_doc = if n_uni == 0 {
        quote! {
            /// The start orientation R_ref (row-major; the model file's `u0` angles).
        }
    } else {
        quote! {
            /// The start chart: R_ref (row-major; the model file's `u0` angles), then the
            /// unilateral states (1 closed where the contact touches at the start, 0 open across a gap).
        }
    };
    // contact physics (docs/design.md, "Physical validity")
    let contact_types = m
        .contacts
        .iter()
        .map(|c| Literal::u8_unsuffixed(c.ctype.code()));
    let mut offsets = Vec::new();
    let mut acc = 0usize;
    for c in &m.contacts {
        offsets.push(lit_usize(acc));
        acc += c.selection.len();
    }
    let selection = m
        .contacts
        .iter()
        .flat_map(|c| c.selection.iter().map(|&d| Literal::u8_unsuffixed(d as u8)));
    let normals = sys.normals.iter().map(|(n, _)| f64_array(n));
    let opt = |v: Option<f64>| match v {
        Some(x) => {
            let x = lit_f64(x);
            quote!(Some(#x))
        }
        None => quote!(None),
    };
    let friction = m.contacts.iter().map(|c| opt(c.friction));
    let torsional = m.contacts.iter().map(|c| opt(c.torsional_friction));
    let min_fn = m.contacts.iter().map(|c| lit_f64(c.min_normal_force));

    let file = quote! {
        use graspc_runtime::math;
        /// Model name.
        pub const NAME: &str = #name;
        /// The model file's description.
        pub const DESCRIPTION: &str = #description;
        /// Whether the model is planar (n_u = 3) rather than spatial (n_u = 6).
        pub const PLANAR: bool = #planar;
        /// Virtual-chain coordinates u (and generalized forces w).
        pub const N_U: usize = #n_u;
        /// Contact force components f.
        pub const N_C: usize = #n_c;
        /// Actuated joints q (and torques τ, stiffnesses k_q).
        pub const N_Q: usize = #n_q;
        /// Synergies σ (and synergy forces η).
        pub const N_S: usize = #n_s;
        /// Dependent variables φ_d = [u, f, τ, q, η]; rows of E.
        pub const N_D: usize = #n_d;
        /// Independent variables φ_i = [w, k_q, σ].
        pub const N_I: usize = #n_i;
        /// All variables φ = [φ_d, φ_i].
        pub const N_PHI: usize = #n_phi;
        /// Contacts.
        pub const N_CONTACTS: usize = #n_k;
        /// Variable names, φ order.
        pub const PHI_NAMES: [&str; N_PHI] = #phi_names;
        /// Variable units, φ order.
        pub const PHI_UNITS: [&str; N_PHI] = #phi_units;
        /// Actuated joints, q order.
        pub const JOINT_NAMES: [&str; N_Q] = #joint_names;
        /// Synergies, σ order.
        pub const SYNERGY_NAMES: [&str; N_S] = #syn_names;
        /// Contacts, file order.
        pub const CONTACT_NAMES: [&str; N_CONTACTS] = #contact_names;
        /// Characteristic length of the model, mm.
        pub const LENGTH_SCALE: f64 = #length_scale;
        /// Characteristic magnitude of each row of E (N for forces, LENGTH_SCALE N·mm for moments).
        pub const RESIDUAL_SCALE: [f64; N_D] = #residual_scale;
        /// Characteristic magnitude of each entry of φ_d.
        pub const VARIABLE_SCALE: [f64; N_D] = #variable_scale;
        /// Which virtual-chain coordinates are angles.
        pub const U_IS_ANGLE: [bool; N_U] = [#(#u_is_angle),*];
        #chart_doc
        pub const N_CHART: usize = #n_chart;
        /// What every function takes as `chart`: the fixed-size storage of a
        /// `graspc_runtime::Chart` (`Chart::params`), whose first N_CHART entries are the chart
        /// parameters, at the same offsets; the entries beyond are not read.
        pub type ChartParams = [f64; graspc_runtime::chart::CHART_CAPACITY];
        #chart0_doc
        pub const CHART0: [f64; N_CHART] = #chart0;
        /// Initial object pose u0 (spatial: x, y, z and ω = 0, the orientation is CHART0).
        pub const U0: [f64; N_U] = #u0;
        /// Initial configuration q0 (q is relative to it).
        pub const Q0: [f64; N_Q] = #q0;
        /// Initial joint stiffness.
        pub const KQ0: [f64; N_Q] = #kq0;
        /// Lower joint stiffness bounds.
        pub const KQ_MIN: [f64; N_Q] = #kq_min;
        /// Upper joint stiffness bounds.
        pub const KQ_MAX: [f64; N_Q] = #kq_max;
        /// Optional σ bounds (lower, upper).
        pub const SIGMA_BOUNDS: Option<([f64; N_S], [f64; N_S])> = #sigma_bounds;
        /// Synergy matrix S, N_Q rows of N_S values.
        pub const SYNERGY_MATRIX: [[f64; N_S]; N_Q] = [#(#s_rows),*];
        /// Object-side contact frames {O_i} in {B}: position (mm, 3) then rotation (row-major, 9).
        pub const OBJECT_FRAMES: [[f64; 12]; N_CONTACTS] = [#(#object_frames),*];
        /// Contact types: 0 hard finger, 1 soft finger, 2 complete.
        pub const CONTACT_TYPES: [u8; N_CONTACTS] = [#(#contact_types),*];
        /// Index in f of each contact's first force component.
        pub const CONTACT_OFFSETS: [usize; N_CONTACTS] = [#(#offsets),*];
        /// Direction of every component of f in its {O_i}: 0..=2 forces along x, y, z, 3..=5 moments about them.
        pub const CONTACT_DIRECTIONS: [u8; N_C] = [#(#selection),*];
        /// Inward unit normal of each contact (into the object), in its {O_i}.
        pub const CONTACT_NORMALS: [[f64; 3]; N_CONTACTS] = [#(#normals),*];
        /// Friction coefficient μ of each contact (|f_t| ≤ μ f_n), when declared.
        pub const CONTACT_FRICTION: [Option<f64>; N_CONTACTS] = [#(#friction),*];
        /// Torsional friction coefficient μ_t of each soft contact, mm (|m_n| ≤ μ_t f_n), when declared.
        pub const CONTACT_TORSIONAL_FRICTION: [Option<f64>; N_CONTACTS] = [#(#torsional),*];
        /// Smallest admissible normal force of each contact, N.
        pub const CONTACT_MIN_NORMAL_FORCE: [f64; N_CONTACTS] = [#(#min_fn),*];
        #unilateral_items
        #soft_items

        #(#fns)*

        #model_impl


    };
    let parsed: syn::File = syn::parse2(file).map_err(|e| CodegenError::Emit {
        model: m.name.clone(),
        message: e.to_string(),
    })?;
    let code = prettyplease::unparse(&parsed);
    let kernel_ops = counts
        .iter()
        .find(|(n, _)| n == "kernel")
        .map_or(0, |(_, c)| c.total());
    let separate: usize = counts
        .iter()
        .filter(|(n, _)| ["residual", "phi_d_star", "phi_i_star"].contains(&n.as_str()))
        .map(|(_, c)| c.total())
        .sum();
    let mut header = String::new();
    header.push_str(&format!(
        "// @generated by {GENERATOR} from models/{name}/model.toml. Do not edit.\n"
    ));
    header.push_str("// Regenerate with `cargo build` (build.rs) or `graspc codegen MODEL_DIR`.\n");
    header.push_str("//\n");
    header.push_str(&format!(
        "// {} model: n_u = {}, n_c = {}, n_q = {}, n_s = {}; φ = [u, f, τ, q, η, w, k_q, σ] (paper eq. 17).\n",
        if planar { "planar" } else { "spatial" },
        sz.n_u,
        sz.n_c,
        sz.n_q,
        sz.n_s
    ));
    header.push_str(
        "// Units: mm, N, rad, N·mm, N·mm/rad, N/mm. Depends on `core` and the `graspc-runtime`\n// crate (no_std, no heap): its `math` module and, for the model type at the end, `GraspModel`.\n",
    );
    let at = if sys.at_origin.is_some() {
        " at the chart origin ω = 0"
    } else {
        ""
    };
    header.push_str(&format!(
        "// Operation count: {kernel_ops} for E + Φ_d* + Φ_i* in the fused `kernel`{at} ({separate} in the three\n// separate functions); Φ_d* has {} and Φ_i* {} structural non-zeros.\n",
        sys.phi_d_star.len(),
        sys.phi_i_star.len()
    ));
    for (n, c) in &counts {
        header.push_str(&format!("//   {n:<26} {}\n", count_doc(c)));
    }
    header.push('\n');
    Ok(header + &code)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_literals_are_parenthesised() {
        assert_eq!(lit_f64(-1.5).to_string(), "(- 1.5)");
        assert_eq!(lit_f64(2.0).to_string(), "2.0");
    }
}
