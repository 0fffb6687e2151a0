//! The symbolic engine: an expression graph with structural sharing (hash-consing),
//! constant folding and algebraic simplification at construction, exact forward
//! differentiation with memoisation, and a tape interpreter over the same graph.
//!
//! Every node is created through [`Graph`], which returns the existing node when an
//! identical one is already present, so equal subexpressions are one node: common
//! subexpression elimination is a property of the graph, and the emitter binds every
//! node used by an output exactly once.

use std::collections::HashMap;

/// sin and cos of a constant angle, exact at the multiples of π/2.
///
/// An angle written in a model file as a multiple of π/2 (an URDF `rpy` of
/// `1.5707963267948966`, or `π/2` computed in f64) is the double nearest to it, not the
/// multiple itself, so the library's sin/cos return rounding noise instead of 0
/// (cos(π/2) = 6.1e-17, sin(π) = 1.2e-16) and ±(1 − ε/2) instead of ±1; that noise
/// then spreads through every product of frame constants. The angle is taken as the
/// exact multiple k·π/2 when the small one of |sin x|, |cos x| (which equals the
/// distance |x − k·π/2| to first order) is at most one unit in the last place of x: the
/// double nearest to k·π/2 is within half an ulp of it, and one computed as
/// `k as f64 * FRAC_PI_2` within one. No angle that a file states to its printed
/// precision is closer to a multiple of π/2 without meaning it (a 5-digit `1.5708` is
/// 3.7e-6 away, ten orders above the threshold of 2.2e-16).
pub fn exact_sin_cos(x: f64) -> (f64, f64) {
    let (s, c) = x.sin_cos();
    if !x.is_finite() || x == 0.0 {
        return (s, c);
    }
    let ulp = f64::from_bits(x.abs().to_bits() + 1) - x.abs();
    if c.abs() <= ulp {
        (s.signum(), 0.0)
    } else if s.abs() <= ulp {
        (0.0, c.signum())
    } else {
        (s, c)
    }
}

/// Handle of a node in a [`Graph`]. Handles are ordered topologically: a node's
/// operands always have smaller handles than the node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(pub u32);

impl Id {
    fn ix(self) -> usize {
        self.0 as usize
    }
}

/// One operation of the graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, stored by its bit pattern (never NaN; `-0.0` is normalised to `0.0`).
    Const(u64),
    /// The input variable with this index.
    Var(u32),
    /// Sum of two nodes (operands in canonical order).
    Add(Id, Id),
    /// Product of two nodes (operands in canonical order).
    Mul(Id, Id),
    /// Negation.
    Neg(Id),
    /// Sine.
    Sin(Id),
    /// Cosine.
    Cos(Id),
}

/// An expression graph over `n_vars` input variables.
#[derive(Debug, Clone)]
pub struct Graph {
    nodes: Vec<Node>,
    lookup: HashMap<Node, Id>,
    /// For every node, the variables it depends on (bit set, `words` u64 per node).
    deps: Vec<u64>,
    words: usize,
    n_vars: usize,
    diff_memo: HashMap<(Id, u32), Id>,
    /// Set when a node was refused because the graph reached
    /// [`crate::limits::MAX_GRAPH_NODES`]; the graph is then unusable.
    overflowed: bool,
}

impl Graph {
    /// A graph over `n_vars` variables.
    pub fn new(n_vars: usize) -> Self {
        let words = n_vars.div_ceil(64).max(1);
        let mut g = Graph {
            nodes: Vec::new(),
            lookup: HashMap::new(),
            deps: Vec::new(),
            words,
            n_vars,
            diff_memo: HashMap::new(),
            overflowed: false,
        };
        // handles 0 and 1 are the constants 0 and 1
        g.constant(0.0);
        g.constant(1.0);
        g
    }

    /// Number of input variables.
    pub fn n_vars(&self) -> usize {
        self.n_vars
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the graph has no nodes (never true: 0 and 1 always exist).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind a handle.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.ix()]
    }

    /// The handle of a node if the graph holds it.
    pub fn find(&self, node: Node) -> Option<Id> {
        self.lookup.get(&node).copied()
    }

    /// The constant 0.
    pub fn zero(&self) -> Id {
        Id(0)
    }

    /// The constant 1.
    pub fn one(&self) -> Id {
        Id(1)
    }

    /// The value of a constant node.
    pub fn const_value(&self, id: Id) -> Option<f64> {
        match self.nodes[id.ix()] {
            Node::Const(b) => Some(f64::from_bits(b)),
            _ => None,
        }
    }

    /// Whether `id` is the constant 0.
    pub fn is_zero(&self, id: Id) -> bool {
        self.const_value(id) == Some(0.0)
    }

    /// Whether the graph hit [`crate::limits::MAX_GRAPH_NODES`]: nodes beyond it were
    /// replaced by 0, so the expressions are wrong and must not be used.
    pub fn overflowed(&self) -> bool {
        self.overflowed
    }

    fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.lookup.get(&node) {
            return id;
        }
        if self.nodes.len() >= crate::limits::MAX_GRAPH_NODES {
            // refuse to grow; the builder reports the limit when it is done
            self.overflowed = true;
            return Id(0);
        }
        let id = Id(u32::try_from(self.nodes.len()).unwrap_or(u32::MAX));
        let mut d = vec![0u64; self.words];
        match node {
            Node::Const(_) => {}
            Node::Var(v) => d[v as usize / 64] |= 1u64 << (v % 64),
            Node::Add(a, b) | Node::Mul(a, b) => {
                for (w, slot) in d.iter_mut().enumerate() {
                    *slot = self.deps[a.ix() * self.words + w] | self.deps[b.ix() * self.words + w];
                }
            }
            Node::Neg(a) | Node::Sin(a) | Node::Cos(a) => {
                d.copy_from_slice(&self.deps[a.ix() * self.words..(a.ix() + 1) * self.words]);
            }
        }
        self.nodes.push(node);
        self.deps.extend_from_slice(&d);
        self.lookup.insert(node, id);
        id
    }

    /// Whether node `id` depends on variable `var`.
    pub fn depends_on(&self, id: Id, var: u32) -> bool {
        self.deps[id.ix() * self.words + var as usize / 64] & (1u64 << (var % 64)) != 0
    }

    /// A constant. Non-finite values are a bug of the caller (model values are validated
    /// before they reach the graph); they are stored as 0 to keep the graph well formed.
    pub fn constant(&mut self, v: f64) -> Id {
        let v = if v == 0.0 || !v.is_finite() { 0.0 } else { v };
        self.intern(Node::Const(v.to_bits()))
    }

    /// Input variable `i`.
    pub fn var(&mut self, i: usize) -> Id {
        self.intern(Node::Var(u32::try_from(i).unwrap_or(u32::MAX)))
    }

    /// a + b, simplified.
    // float comparisons read better as guards than as float literal patterns
    #[allow(clippy::redundant_guards)]
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        match (self.const_value(a), self.const_value(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(x), None) if x == 0.0 => return b,
            (None, Some(y)) if y == 0.0 => return a,
            _ => {}
        }
        // a + (-a) = 0
        if let Node::Neg(n) = self.node(b)
            && n == a
        {
            return self.zero();
        }
        if let Node::Neg(n) = self.node(a)
            && n == b
        {
            return self.zero();
        }
        // (-x) + (-y) = -(x + y)
        if let (Node::Neg(x), Node::Neg(y)) = (self.node(a), self.node(b)) {
            let s = self.add(x, y);
            return self.neg(s);
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Node::Add(a, b))
    }

    /// a − b, simplified.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        let nb = self.neg(b);
        self.add(a, nb)
    }

    /// a · b, simplified.
    #[allow(clippy::redundant_guards)]
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        match (self.const_value(a), self.const_value(b)) {
            (Some(x), Some(y)) => return self.constant(x * y),
            (Some(x), _) if x == 0.0 => return self.zero(),
            (_, Some(y)) if y == 0.0 => return self.zero(),
            (Some(x), _) if x == 1.0 => return b,
            (_, Some(y)) if y == 1.0 => return a,
            (Some(x), _) if x == -1.0 => return self.neg(b),
            (_, Some(y)) if y == -1.0 => return self.neg(a),
            _ => {}
        }
        // pull negations out: (-x)·y = -(x·y)
        if let Node::Neg(x) = self.node(a) {
            let p = self.mul(x, b);
            return self.neg(p);
        }
        if let Node::Neg(y) = self.node(b) {
            let p = self.mul(a, y);
            return self.neg(p);
        }
        // c1 · (c2 · x) = (c1 c2) · x, whichever side the constants are on
        let (c, other) = match (self.const_value(a), self.const_value(b)) {
            (Some(c), None) => (Some(c), b),
            (None, Some(c)) => (Some(c), a),
            _ => (None, a),
        };
        if let Some(c1) = c
            && let Node::Mul(l, r) = self.node(other)
        {
            let inner = match (self.const_value(l), self.const_value(r)) {
                (Some(c2), _) => Some((c2, r)),
                (_, Some(c2)) => Some((c2, l)),
                _ => None,
            };
            if let Some((c2, x)) = inner {
                let k = self.constant(c1 * c2);
                return self.mul(k, x);
            }
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Node::Mul(a, b))
    }

    /// −a, simplified.
    pub fn neg(&mut self, a: Id) -> Id {
        if let Some(x) = self.const_value(a) {
            return self.constant(-x);
        }
        if let Node::Neg(x) = self.node(a) {
            return x;
        }
        self.intern(Node::Neg(a))
    }

    /// sin(a), simplified.
    pub fn sin(&mut self, a: Id) -> Id {
        if let Some(x) = self.const_value(a) {
            return self.constant(exact_sin_cos(x).0);
        }
        if let Node::Neg(x) = self.node(a) {
            let s = self.sin(x);
            return self.neg(s);
        }
        self.intern(Node::Sin(a))
    }

    /// cos(a), simplified.
    pub fn cos(&mut self, a: Id) -> Id {
        if let Some(x) = self.const_value(a) {
            return self.constant(exact_sin_cos(x).1);
        }
        if let Node::Neg(x) = self.node(a) {
            return self.cos(x);
        }
        self.intern(Node::Cos(a))
    }

    /// Sum of several nodes.
    pub fn sum(&mut self, terms: impl IntoIterator<Item = Id>) -> Id {
        let mut acc = self.zero();
        for t in terms {
            acc = self.add(acc, t);
        }
        acc
    }

    /// Exact derivative ∂a/∂x_var, memoised (forward mode over the graph).
    pub fn diff(&mut self, a: Id, var: usize) -> Id {
        let v = u32::try_from(var).unwrap_or(u32::MAX);
        self.diff_inner(a, v)
    }

    fn diff_inner(&mut self, a: Id, v: u32) -> Id {
        if !self.depends_on(a, v) {
            return self.zero();
        }
        if let Some(&d) = self.diff_memo.get(&(a, v)) {
            return d;
        }
        let d = match self.node(a) {
            Node::Const(_) => self.zero(),
            Node::Var(i) => {
                if i == v {
                    self.one()
                } else {
                    self.zero()
                }
            }
            Node::Add(x, y) => {
                let dx = self.diff_inner(x, v);
                let dy = self.diff_inner(y, v);
                self.add(dx, dy)
            }
            Node::Mul(x, y) => {
                let dx = self.diff_inner(x, v);
                let dy = self.diff_inner(y, v);
                let l = self.mul(dx, y);
                let r = self.mul(x, dy);
                self.add(l, r)
            }
            Node::Neg(x) => {
                let dx = self.diff_inner(x, v);
                self.neg(dx)
            }
            Node::Sin(x) => {
                let dx = self.diff_inner(x, v);
                let c = self.cos(x);
                self.mul(c, dx)
            }
            Node::Cos(x) => {
                let dx = self.diff_inner(x, v);
                let s = self.sin(x);
                let ns = self.neg(s);
                self.mul(ns, dx)
            }
        };
        self.diff_memo.insert((a, v), d);
        d
    }

    /// A copy of the graph with `extra` more input variables, numbered
    /// `n_vars .. n_vars + extra` (every node keeps its handle).
    pub fn with_extra_vars(&self, extra: usize) -> Graph {
        let n_vars = self.n_vars + extra;
        let words = n_vars.div_ceil(64).max(1);
        let mut deps = vec![0u64; self.nodes.len() * words];
        for (k, chunk) in self.deps.chunks_exact(self.words).enumerate() {
            deps[k * words..k * words + self.words].copy_from_slice(chunk);
        }
        Graph {
            nodes: self.nodes.clone(),
            lookup: self.lookup.clone(),
            deps,
            words,
            n_vars,
            diff_memo: self.diff_memo.clone(),
            overflowed: self.overflowed,
        }
    }

    /// Forward-mode directional derivative (a Jacobian-vector product, exact): for
    /// every output o, Σ_j ∂o/∂x_j · `dir[j]`, where `dir[j]` is the node of the
    /// tangent of variable j (variables beyond `dir.len()` have tangent 0). One pass
    /// over the nodes the outputs need, in topological order; the tangent nodes are
    /// built with the same simplifications and hash-consing as every other node.
    pub fn jvp(&mut self, outputs: &[Id], dir: &[Id]) -> Vec<Id> {
        let order = self.reachable(outputs);
        let mut dot: HashMap<Id, Id> = HashMap::with_capacity(order.len());
        let tangent = |g: &Graph, dot: &HashMap<Id, Id>, id: Id| -> Id {
            match g.node(id) {
                Node::Const(_) => g.zero(),
                Node::Var(i) => dir.get(i as usize).copied().unwrap_or(g.zero()),
                _ => dot.get(&id).copied().unwrap_or(g.zero()),
            }
        };
        for id in order {
            let d = match self.node(id) {
                Node::Add(a, b) => {
                    let (da, db) = (tangent(self, &dot, a), tangent(self, &dot, b));
                    self.add(da, db)
                }
                Node::Mul(a, b) => {
                    let (da, db) = (tangent(self, &dot, a), tangent(self, &dot, b));
                    let l = self.mul(da, b);
                    let r = self.mul(a, db);
                    self.add(l, r)
                }
                Node::Neg(a) => {
                    let da = tangent(self, &dot, a);
                    self.neg(da)
                }
                Node::Sin(a) => {
                    let da = tangent(self, &dot, a);
                    let c = self.cos(a);
                    self.mul(c, da)
                }
                Node::Cos(a) => {
                    let da = tangent(self, &dot, a);
                    let s = self.sin(a);
                    let ns = self.neg(s);
                    self.mul(ns, da)
                }
                Node::Const(_) | Node::Var(_) => continue,
            };
            dot.insert(id, d);
        }
        outputs.iter().map(|&o| tangent(self, &dot, o)).collect()
    }

    /// The outputs with some variables replaced by constants (`values[k] = (variable,
    /// value)`), rebuilt through the simplifying constructors so that everything the
    /// constants decide folds away (sin 0 = 0, x·0 = 0, ...). Nodes that depend on no
    /// replaced variable are kept as they are.
    pub fn substitute(&mut self, outputs: &[Id], values: &[(usize, f64)]) -> Vec<Id> {
        let order = self.reachable(outputs);
        let mut map: HashMap<Id, Id> = HashMap::with_capacity(order.len());
        for &(v, x) in values {
            let var = self.var(v);
            let c = self.constant(x);
            map.insert(var, c);
        }
        let vars: Vec<u32> = values
            .iter()
            .map(|&(v, _)| u32::try_from(v).unwrap_or(u32::MAX))
            .collect();
        let get = |map: &HashMap<Id, Id>, id: Id| map.get(&id).copied().unwrap_or(id);
        for id in order {
            if !vars.iter().any(|&v| self.depends_on(id, v)) {
                continue;
            }
            let n = match self.node(id) {
                Node::Add(a, b) => {
                    let (a, b) = (get(&map, a), get(&map, b));
                    self.add(a, b)
                }
                Node::Mul(a, b) => {
                    let (a, b) = (get(&map, a), get(&map, b));
                    self.mul(a, b)
                }
                Node::Neg(a) => {
                    let a = get(&map, a);
                    self.neg(a)
                }
                Node::Sin(a) => {
                    let a = get(&map, a);
                    self.sin(a)
                }
                Node::Cos(a) => {
                    let a = get(&map, a);
                    self.cos(a)
                }
                Node::Const(_) | Node::Var(_) => continue,
            };
            map.insert(id, n);
        }
        outputs.iter().map(|&o| get(&map, o)).collect()
    }

    /// The outputs with like terms of their sums collected: each sum, read through the
    /// sums and negations that only it uses (and through products by a constant), is a
    /// list of terms with coefficients; terms that are the same node are merged, and a
    /// sum in which a merge happened is rebuilt from the merged terms, those whose
    /// coefficients cancel left out. Differentiation leaves such sums behind (at the chart
    /// origin ω = 0 the derivatives of R(ω) give x + y − x and the like), and no
    /// constructor sees them: each sees two operands. The result is algebraically the
    /// same; the rebuilt sums round differently from the old ones. Sums without a merge,
    /// and every other node, keep their structure (rebuilt only where an operand was).
    pub fn collect_like_terms(&mut self, outputs: &[Id]) -> Vec<Id> {
        let order = self.reachable(outputs);
        let operands = |n: Node| -> [Option<Id>; 2] {
            match n {
                Node::Add(a, b) | Node::Mul(a, b) => [Some(a), Some(b)],
                Node::Neg(a) | Node::Sin(a) | Node::Cos(a) => [Some(a), None],
                Node::Const(_) | Node::Var(_) => [None, None],
            }
        };
        // uses within these outputs (an output counts as one more)
        let mut uses: HashMap<Id, u32> = HashMap::with_capacity(order.len());
        for &id in &order {
            for op in operands(self.node(id)).into_iter().flatten() {
                *uses.entry(op).or_default() += 1;
            }
        }
        for &o in outputs {
            *uses.entry(o).or_default() += 1;
        }
        let single = |uses: &HashMap<Id, u32>, id: Id| uses.get(&id) == Some(&1);
        // a sum used once by a sum (directly or through a negation used once) is read as
        // part of that sum: it is not rebuilt on its own
        let mut absorbed: std::collections::HashSet<Id> = std::collections::HashSet::new();
        for &id in order.iter().rev() {
            let n = self.node(id);
            let reads_through = match n {
                Node::Add(..) => true,
                Node::Neg(_) => absorbed.contains(&id),
                _ => false,
            };
            if !reads_through {
                continue;
            }
            for op in operands(n).into_iter().flatten() {
                if single(&uses, op) && matches!(self.node(op), Node::Add(..) | Node::Neg(_)) {
                    absorbed.insert(op);
                }
            }
        }
        let mut map: HashMap<Id, Id> = HashMap::with_capacity(order.len());
        let get = |map: &HashMap<Id, Id>, id: Id| map.get(&id).copied().unwrap_or(id);
        for id in order {
            let n = self.node(id);
            let rebuilt = match n {
                Node::Add(a, b) if !absorbed.contains(&id) => {
                    // the terms (mapped) with their coefficients, in first-seen order
                    let mut terms: Vec<(Id, f64)> = Vec::new();
                    let mut at: HashMap<Id, usize> = HashMap::new();
                    let mut n_read = 0usize;
                    let mut stack = vec![(b, 1.0), (a, 1.0)];
                    while let Some((t, c)) = stack.pop() {
                        match self.node(t) {
                            Node::Add(x, y) if absorbed.contains(&t) => {
                                stack.push((y, c));
                                stack.push((x, c));
                                continue;
                            }
                            Node::Neg(x) if absorbed.contains(&t) || !single(&uses, x) => {
                                stack.push((x, -c));
                                continue;
                            }
                            _ => {}
                        }
                        let (t, c) = match self.node(t) {
                            Node::Mul(x, y) => match (self.const_value(x), self.const_value(y)) {
                                (Some(k), None) => (y, c * k),
                                (None, Some(k)) => (x, c * k),
                                _ => (t, c),
                            },
                            _ => (t, c),
                        };
                        n_read += 1;
                        let t = get(&map, t);
                        match at.get(&t) {
                            Some(&k) => terms[k].1 += c,
                            None => {
                                at.insert(t, terms.len());
                                terms.push((t, c));
                            }
                        }
                    }
                    if terms.len() < n_read {
                        let mut acc = self.zero();
                        for (t, c) in terms {
                            let term = if c == 1.0 {
                                t
                            } else if c == -1.0 {
                                self.neg(t)
                            } else {
                                let k = self.constant(c);
                                self.mul(k, t)
                            };
                            acc = self.add(acc, term);
                        }
                        acc
                    } else {
                        let (a2, b2) = (get(&map, a), get(&map, b));
                        if (a2, b2) == (a, b) {
                            id
                        } else {
                            self.add(a2, b2)
                        }
                    }
                }
                Node::Add(a, b) => {
                    let (a2, b2) = (get(&map, a), get(&map, b));
                    if (a2, b2) == (a, b) {
                        id
                    } else {
                        self.add(a2, b2)
                    }
                }
                Node::Mul(a, b) => {
                    let (a2, b2) = (get(&map, a), get(&map, b));
                    if (a2, b2) == (a, b) {
                        id
                    } else {
                        self.mul(a2, b2)
                    }
                }
                Node::Neg(a) => {
                    let a2 = get(&map, a);
                    if a2 == a { id } else { self.neg(a2) }
                }
                Node::Sin(a) => {
                    let a2 = get(&map, a);
                    if a2 == a { id } else { self.sin(a2) }
                }
                Node::Cos(a) => {
                    let a2 = get(&map, a);
                    if a2 == a { id } else { self.cos(a2) }
                }
                Node::Const(_) | Node::Var(_) => continue,
            };
            if rebuilt != id {
                map.insert(id, rebuilt);
            }
        }
        outputs.iter().map(|&o| get(&map, o)).collect()
    }

    /// The nodes the given outputs need, in topological (handle) order, without
    /// constants and variables.
    pub fn reachable(&self, outputs: &[Id]) -> Vec<Id> {
        let mut mark = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = outputs.to_vec();
        while let Some(id) = stack.pop() {
            if mark[id.ix()] {
                continue;
            }
            mark[id.ix()] = true;
            match self.nodes[id.ix()] {
                Node::Add(a, b) | Node::Mul(a, b) => {
                    stack.push(a);
                    stack.push(b);
                }
                Node::Neg(a) | Node::Sin(a) | Node::Cos(a) => stack.push(a),
                Node::Const(_) | Node::Var(_) => {}
            }
        }
        (0..self.nodes.len())
            .filter(|&i| mark[i] && !matches!(self.nodes[i], Node::Const(_) | Node::Var(_)))
            .map(|i| Id(u32::try_from(i).unwrap_or(u32::MAX)))
            .collect()
    }

    /// Compile the outputs into a [`Tape`] for repeated numeric evaluation.
    pub fn tape(&self, outputs: &[Id]) -> Tape {
        let order = self.reachable(outputs);
        let mut slot_of: HashMap<Id, Operand> = HashMap::new();
        let mut ops = Vec::with_capacity(order.len());
        let operand = |id: Id, slot_of: &HashMap<Id, Operand>| -> Operand {
            match self.nodes[id.ix()] {
                Node::Const(b) => Operand::Const(f64::from_bits(b)),
                Node::Var(i) => Operand::Var(i as usize),
                _ => slot_of[&id],
            }
        };
        for (slot, &id) in order.iter().enumerate() {
            let op = match self.nodes[id.ix()] {
                Node::Add(a, b) => TapeOp::Add(operand(a, &slot_of), operand(b, &slot_of)),
                Node::Mul(a, b) => TapeOp::Mul(operand(a, &slot_of), operand(b, &slot_of)),
                Node::Neg(a) => TapeOp::Neg(operand(a, &slot_of)),
                Node::Sin(a) => TapeOp::Sin(operand(a, &slot_of)),
                Node::Cos(a) => TapeOp::Cos(operand(a, &slot_of)),
                Node::Const(_) | Node::Var(_) => continue,
            };
            ops.push(op);
            slot_of.insert(id, Operand::Slot(slot));
        }
        let outputs = outputs.iter().map(|&o| operand(o, &slot_of)).collect();
        Tape {
            ops,
            outputs,
            n_vars: self.n_vars,
        }
    }

    /// Count the arithmetic operations (one per non-leaf node) the outputs need.
    pub fn op_count(&self, outputs: &[Id]) -> OpCount {
        let mut c = OpCount::default();
        for id in self.reachable(outputs) {
            match self.nodes[id.ix()] {
                Node::Add(..) => c.add += 1,
                Node::Mul(..) => c.mul += 1,
                Node::Neg(..) => c.neg += 1,
                Node::Sin(..) | Node::Cos(..) => c.trig += 1,
                _ => {}
            }
        }
        c
    }
}

/// Operation counts of a generated function.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Negations.
    pub neg: usize,
    /// Sines and cosines.
    pub trig: usize,
}

impl OpCount {
    /// Total number of operations.
    pub fn total(&self) -> usize {
        self.add + self.mul + self.neg + self.trig
    }
}

/// An operand of a tape operation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Operand {
    /// A constant.
    Const(f64),
    /// An input variable.
    Var(usize),
    /// The result of an earlier operation.
    Slot(usize),
}

/// One tape operation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TapeOp {
    /// a + b
    Add(Operand, Operand),
    /// a · b
    Mul(Operand, Operand),
    /// −a
    Neg(Operand),
    /// sin a
    Sin(Operand),
    /// cos a
    Cos(Operand),
}

/// A straight-line program evaluating a set of outputs: the interpreter's form of the
/// same graph the emitter turns into Rust.
#[derive(Debug, Clone)]
pub struct Tape {
    ops: Vec<TapeOp>,
    outputs: Vec<Operand>,
    n_vars: usize,
}

impl Tape {
    /// Number of outputs.
    pub fn n_outputs(&self) -> usize {
        self.outputs.len()
    }

    /// Number of input variables.
    pub fn n_vars(&self) -> usize {
        self.n_vars
    }

    /// The operations, in evaluation order: operation k writes slot k.
    pub fn ops(&self) -> &[TapeOp] {
        &self.ops
    }

    /// The outputs, in order.
    pub fn outputs(&self) -> &[Operand] {
        &self.outputs
    }

    /// Evaluate at `vars` into `out`, using `work` as scratch (resized as needed).
    /// Panics if `vars` or `out` have the wrong length (a caller bug, not user input).
    pub fn eval(&self, vars: &[f64], work: &mut Vec<f64>, out: &mut [f64]) {
        assert_eq!(vars.len(), self.n_vars, "tape input length");
        assert_eq!(out.len(), self.outputs.len(), "tape output length");
        work.clear();
        work.reserve(self.ops.len());
        let get = |o: Operand, work: &Vec<f64>| -> f64 {
            match o {
                Operand::Const(c) => c,
                Operand::Var(i) => vars[i],
                Operand::Slot(s) => work[s],
            }
        };
        for op in &self.ops {
            let v = match *op {
                TapeOp::Add(a, b) => get(a, work) + get(b, work),
                TapeOp::Mul(a, b) => get(a, work) * get(b, work),
                TapeOp::Neg(a) => -get(a, work),
                TapeOp::Sin(a) => get(a, work).sin(),
                TapeOp::Cos(a) => get(a, work).cos(),
            };
            work.push(v);
        }
        for (o, &src) in out.iter_mut().zip(&self.outputs) {
            *o = get(src, work);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hash_consing_shares_equal_subexpressions() {
        let mut g = Graph::new(2);
        let x = g.var(0);
        let y = g.var(1);
        let a = g.mul(x, y);
        let b = g.mul(y, x);
        assert_eq!(a, b);
        let n = g.len();
        let s1 = g.sin(a);
        let s2 = g.sin(b);
        assert_eq!(s1, s2);
        assert_eq!(g.len(), n + 1);
    }

    #[test]
    fn simplification_folds_constants_and_identities() {
        let mut g = Graph::new(1);
        let x = g.var(0);
        let two = g.constant(2.0);
        let three = g.constant(3.0);
        let five = g.add(two, three);
        assert_eq!(g.const_value(five), Some(5.0));
        let z = g.zero();
        assert_eq!(g.add(x, z), x);
        let o = g.one();
        assert_eq!(g.mul(x, o), x);
        let xz = g.mul(x, z);
        assert!(g.is_zero(xz));
        let nx = g.neg(x);
        assert_eq!(g.neg(nx), x);
        let sum = g.add(x, nx);
        assert!(g.is_zero(sum));
        let c = g.cos(nx);
        let cx = g.cos(x);
        assert_eq!(c, cx);
        let t = g.mul(two, x);
        let u = g.mul(three, t);
        let six = g.constant(6.0);
        assert_eq!(u, g.mul(six, x));
    }

    #[test]
    fn like_terms_are_collected_and_shared_sums_kept() {
        // the at-origin pattern: (p + s + (s − t)) + (q + t + (t − s)) = p + q + s + t
        let mut g = Graph::new(5);
        let [p, q, s, t, w] = [0, 1, 2, 3, 4].map(|i| g.var(i));
        let st = g.sub(s, t);
        let ts = g.sub(t, s);
        let l = g.add(p, s);
        let l = g.add(l, st);
        let r = g.add(q, t);
        let r = g.add(r, ts);
        let f = g.add(l, r);
        // 2w + 3w = 5w; and a sum used twice (h) is a term, not read through
        let two = g.constant(2.0);
        let three = g.constant(3.0);
        let a = g.mul(two, w);
        let b = g.mul(three, w);
        let k = g.add(a, b);
        let h = g.add(p, q);
        let sq = g.mul(h, h);
        let u = g.add(h, sq);
        let hn = g.neg(h);
        let v = g.add(u, hn);
        let out = g.collect_like_terms(&[f, k, v]);
        let c = g.op_count(&out[..1]);
        assert_eq!(
            (c.add, c.mul, c.neg),
            (3, 0, 0),
            "p + q + s + t: three additions"
        );
        let five = g.constant(5.0);
        assert_eq!(out[1], g.mul(five, w));
        // h + h² − h = h², and h itself is still the shared node
        assert_eq!(out[2], sq);
        // values agree with the original expressions at a point
        let x = [0.3, -1.7, 2.9, 0.45, -0.8];
        let eval = |g: &Graph, ids: &[Id]| {
            let tape = g.tape(ids);
            let mut out = vec![0.0; ids.len()];
            tape.eval(&x, &mut Vec::new(), &mut out);
            out
        };
        let (before, after) = (eval(&g, &[f, k, v]), eval(&g, &out));
        for (b, a) in before.iter().zip(&after) {
            assert!((b - a).abs() <= 1e-15 * b.abs().max(1.0), "{b} vs {a}");
        }
        // a sum without a like term keeps its node
        let plain = g.add(p, w);
        assert_eq!(g.collect_like_terms(&[plain]), vec![plain]);
    }

    #[test]
    fn jvp_equals_the_sum_of_partial_derivatives() {
        // f = sin(x·y) + x·cos(y) along (a, b): the directional derivative is
        // a ∂f/∂x + b ∂f/∂y, exactly the same expression as the sum of the partials.
        let g0 = Graph::new(2);
        let mut g = g0.with_extra_vars(2);
        let x = g.var(0);
        let y = g.var(1);
        let xy = g.mul(x, y);
        let s = g.sin(xy);
        let cy = g.cos(y);
        let xc = g.mul(x, cy);
        let f = g.add(s, xc);
        let (a, b) = (g.var(2), g.var(3));
        let d = g.jvp(&[f], &[a, b])[0];
        let vars = [0.7, -1.3, 0.4, 2.1];
        let mut work = Vec::new();
        let mut out = [0.0];
        g.tape(&[d]).eval(&vars, &mut work, &mut out);
        let (xv, yv, av, bv) = (vars[0], vars[1], vars[2], vars[3]);
        let dfx = (xv * yv).cos() * yv + yv.cos();
        let dfy = (xv * yv).cos() * xv - xv * yv.sin();
        // the same operations in a different order: a few ulps
        assert!((out[0] - (av * dfx + bv * dfy)).abs() < 1e-14);
        // the direction variables are real variables of the extended graph
        assert!(g.depends_on(d, 2) && g.depends_on(d, 3) && !g.depends_on(f, 2));
    }

    #[test]
    fn derivatives_match_calculus() {
        // f = sin(x·y) + cos(x)·x
        let mut g = Graph::new(2);
        let x = g.var(0);
        let y = g.var(1);
        let xy = g.mul(x, y);
        let s = g.sin(xy);
        let c = g.cos(x);
        let cx = g.mul(c, x);
        let f = g.add(s, cx);
        let dfdx = g.diff(f, 0);
        let dfdy = g.diff(f, 1);
        let d2 = g.diff(dfdx, 1);
        let tape = g.tape(&[f, dfdx, dfdy, d2]);
        let (xv, yv) = (0.7_f64, -1.3_f64);
        let mut out = [0.0; 4];
        tape.eval(&[xv, yv], &mut Vec::new(), &mut out);
        let exact = [
            (xv * yv).sin() + xv.cos() * xv,
            yv * (xv * yv).cos() - xv.sin() * xv + xv.cos(),
            xv * (xv * yv).cos(),
            (xv * yv).cos() - xv * yv * (xv * yv).sin(),
        ];
        for (a, b) in out.iter().zip(exact) {
            assert!((a - b).abs() <= 1e-14 * (1.0 + b.abs()), "{a} vs {b}");
        }
    }

    #[test]
    fn independent_variables_have_zero_derivative() {
        let mut g = Graph::new(3);
        let x = g.var(0);
        let s = g.sin(x);
        let ds = g.diff(s, 2);
        assert!(g.is_zero(ds));
    }
}
