//! Where the Rust module binds each shared subexpression: the scope tree of the generated
//! code's blocks (a `Seq` block per `and`/`or` and piecewise, a `Strict` one per relation and
//! branch value), and for each shared node the innermost block holding all its uses, before
//! the first child that needs it.

use super::{EId, FId, Gen, Kind, SId, Scope};
use corners_expr::dag::{ENode, FNode};
use std::collections::{BTreeMap, BTreeSet};

impl Gen {
    // ---- scopes and binding placement -----------------------------------------------------

    fn new_scope(&mut self, parent: Option<SId>, kind: Kind) -> SId {
        let depth = parent.map_or(0, |p| self.scopes[p].depth + 1);
        let id = self.scopes.len();
        self.scopes.push(Scope {
            parent,
            depth,
            kind,
            children: Vec::new(),
        });
        if let Some(p) = parent {
            self.scopes[p].children.push(id);
        }
        id
    }

    pub(super) fn build_scopes(&mut self, root: FId) {
        self.walk_formula(root, None);
    }

    fn walk_formula(&mut self, f: FId, parent: Option<SId>) {
        let node = self.dag.formula(f).clone();
        let kind = match node {
            FNode::And(_) | FNode::Or(_) => Kind::Seq,
            _ => Kind::Strict,
        };
        let s = self.new_scope(parent, kind);
        self.f_scope.insert(f, s);
        match node {
            FNode::True | FNode::False => {}
            FNode::Rel(a, _, b) => {
                self.walk_expr(a, s);
                self.walk_expr(b, s);
            }
            FNode::And(ps) | FNode::Or(ps) => {
                for p in ps {
                    self.walk_formula(p, Some(s));
                }
            }
            FNode::Not(p) => self.walk_formula(p, Some(s)),
        }
    }

    fn walk_expr(&mut self, e: EId, scope: SId) {
        if self.shared[e] {
            self.direct.entry(e).or_default().push(scope);
            return;
        }
        match self.dag.expr(e).clone() {
            ENode::Num(_) | ENode::Pi | ENode::Sym(_) => {}
            ENode::Add(cs) | ENode::Mul(cs) | ENode::Root(cs, _) => {
                for c in cs {
                    self.walk_expr(c, scope);
                }
            }
            ENode::Pow(b, x) => {
                self.walk_expr(b, scope);
                self.walk_expr(x, scope);
            }
            ENode::Func(_, a) => self.walk_expr(a, scope),
            ENode::Piecewise(bs) => {
                let p = self.new_scope(Some(scope), Kind::Seq);
                self.p_scope.insert(e, p);
                for (i, (v, c)) in bs.into_iter().enumerate() {
                    self.walk_formula(c, Some(p));
                    let vs = self.new_scope(Some(p), Kind::Strict);
                    self.v_scope.insert((e, i), vs);
                    self.walk_expr(v, vs);
                }
            }
        }
    }

    /// Shared expressions referenced directly by the definition of `e` (not through another
    /// shared one).
    fn def_refs(&self, e: EId, out: &mut BTreeSet<EId>, top: bool) {
        if !top && self.shared[e] {
            out.insert(e);
            return;
        }
        match &self.dag.expr(e) {
            ENode::Num(_) | ENode::Pi | ENode::Sym(_) => {}
            ENode::Add(cs) | ENode::Mul(cs) | ENode::Root(cs, _) => {
                for &c in cs {
                    self.def_refs(c, out, false);
                }
            }
            ENode::Pow(b, x) => {
                self.def_refs(*b, out, false);
                self.def_refs(*x, out, false);
            }
            ENode::Func(_, a) => self.def_refs(*a, out, false),
            ENode::Piecewise(bs) => {
                for (v, c) in bs {
                    self.def_refs_formula(*c, out);
                    self.def_refs(*v, out, false);
                }
            }
        }
    }

    fn def_refs_formula(&self, f: FId, out: &mut BTreeSet<EId>) {
        match &self.dag.formula(f) {
            FNode::True | FNode::False => {}
            FNode::Rel(a, _, b) => {
                self.def_refs(*a, out, false);
                self.def_refs(*b, out, false);
            }
            FNode::And(ps) | FNode::Or(ps) => {
                for &p in ps {
                    self.def_refs_formula(p, out);
                }
            }
            FNode::Not(p) => self.def_refs_formula(*p, out),
        }
    }

    fn lca(&self, mut a: SId, mut b: SId) -> SId {
        while self.scopes[a].depth > self.scopes[b].depth {
            a = self.scopes[a].parent.unwrap_or(a);
        }
        while self.scopes[b].depth > self.scopes[a].depth {
            b = self.scopes[b].parent.unwrap_or(b);
        }
        while a != b {
            match (self.scopes[a].parent, self.scopes[b].parent) {
                (Some(pa), Some(pb)) => {
                    a = pa;
                    b = pb;
                }
                _ => break,
            }
        }
        a
    }

    /// The index of the child of `anc` on the path to `s` (`s` strictly below `anc`).
    fn child_index(&self, anc: SId, mut s: SId) -> usize {
        while let Some(p) = self.scopes[s].parent {
            if p == anc {
                return self.scopes[anc]
                    .children
                    .iter()
                    .position(|&c| c == s)
                    .unwrap_or(0);
            }
            s = p;
        }
        0
    }

    pub(super) fn place_bindings(&mut self) {
        // Users of each shared expression among shared definitions.
        let mut users: BTreeMap<EId, Vec<EId>> = BTreeMap::new();
        for id in 0..self.dag.exprs().len() {
            if self.shared[id] {
                let mut refs = BTreeSet::new();
                self.def_refs(id, &mut refs, true);
                for r in refs {
                    users.entry(r).or_default().push(id);
                }
            }
        }
        for id in (0..self.dag.exprs().len()).rev() {
            if !self.shared[id] {
                continue;
            }
            // Sites: (scope, Some(child index) if the site is the scope itself via a user).
            let mut sites: Vec<(SId, Option<usize>)> = Vec::new();
            for &s in self.direct.get(&id).map(Vec::as_slice).unwrap_or(&[]) {
                sites.push((s, None));
            }
            for u in users.get(&id).cloned().unwrap_or_default() {
                if let Some(&(s, k)) = self.bind.get(&u) {
                    sites.push((s, Some(k)));
                }
            }
            let Some(&(first, _)) = sites.first() else {
                continue;
            };
            let scope = sites.iter().fold(first, |acc, &(s, _)| self.lca(acc, s));
            let index = if self.scopes[scope].kind == Kind::Seq {
                sites
                    .iter()
                    .map(|&(s, k)| {
                        if s == scope {
                            k.unwrap_or(0)
                        } else {
                            self.child_index(scope, s)
                        }
                    })
                    .min()
                    .unwrap_or(0)
            } else {
                0
            };
            self.bind.insert(id, (scope, index));
            self.at
                .entry(scope)
                .or_default()
                .entry(index)
                .or_default()
                .push(id);
        }
        for groups in self.at.values_mut() {
            for ids in groups.values_mut() {
                ids.sort_unstable();
            }
        }
    }
}
