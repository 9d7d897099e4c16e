//! Declarative parameter tables: one row per FMI parameter (name pattern, unit, description,
//! range, variability, accessor into the model's parameter struct `P`), from which the
//! variable table (and so `modelDescription.xml`, the C header and the README tables), the
//! start values (read from a default `P`) and the store-to-`P` mapping all come.
//!
//! A row's name and description are templates: `{key}` is replaced by what the FMU's
//! substitution function returns for that key and the row's index (e.g. `{arm}` ->
//! `arm_left`, `{i}` -> `2`). A [`Section`] repeats its groups for each outer index (e.g.
//! the arms), and each group repeats its rows for each inner index (e.g. the links), in
//! the order the rows are written: that order is the order of the value references.

use crate::variables::{Boolean, Integer, Real, TableBuilder, ValueStore};

/// The (outer, inner) index of one expansion of a row, e.g. (arm, link); 0 where unused.
pub type Ix = [usize; 2];

/// Where a parameter's value lives in `P`, and its FMI type.
pub enum Access<P> {
    /// A Real stored as is.
    Real(fn(&mut P, Ix) -> &mut f64),
    /// A Real stored in another form (e.g. the FMU's 0 for an infinite bandwidth).
    RealWith { get: fn(&P, Ix) -> f64, set: fn(&mut P, Ix, f64) },
    /// An Integer in `[min, max]`; `set` refuses what `P` cannot hold.
    Integer { min: i32, max: i32, get: fn(&P, Ix) -> i32, set: fn(&mut P, Ix, i32) -> Result<(), String> },
    /// An Integer choosing one of `items` ([`TableBuilder::selection_parameter`]).
    Selection { items: &'static [(i32, &'static str)], get: fn(&P, Ix) -> i32, set: fn(&mut P, Ix, i32) -> Result<(), String> },
    /// A Boolean stored as is.
    Boolean(fn(&mut P, Ix) -> &mut bool),
}

impl<P> Clone for Access<P> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P> Copy for Access<P> {}

/// One parameter row.
pub struct Param<P> {
    pub name: &'static str,
    pub unit: &'static str,
    /// A unit per inner index, instead of `unit` (e.g. N/m, N/m, N.m/rad along y, z, psi).
    pub units: Option<&'static [&'static str]>,
    pub description: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Settable between communication steps (else fixed at initialization).
    pub tunable: bool,
    pub access: Access<P>,
}

impl<P> Param<P> {
    fn new(name: &'static str, unit: &'static str, description: &'static str, access: Access<P>) -> Self {
        Param { name, unit, units: None, description, min: None, max: None, tunable: false, access }
    }
    /// A fixed Real parameter stored as is in `P`.
    pub fn real(name: &'static str, unit: &'static str, description: &'static str, at: fn(&mut P, Ix) -> &mut f64) -> Self {
        Self::new(name, unit, description, Access::Real(at))
    }
    /// A fixed Real parameter stored in another form.
    pub fn real_with(name: &'static str, unit: &'static str, description: &'static str, get: fn(&P, Ix) -> f64, set: fn(&mut P, Ix, f64)) -> Self {
        Self::new(name, unit, description, Access::RealWith { get, set })
    }
    /// A fixed Integer parameter in `[min, max]`.
    pub fn integer(name: &'static str, min: i32, max: i32, description: &'static str, get: fn(&P, Ix) -> i32, set: fn(&mut P, Ix, i32) -> Result<(), String>) -> Self {
        Self::new(name, "", description, Access::Integer { min, max, get, set })
    }
    /// A fixed Integer parameter choosing one of `items`.
    pub fn selection(
        name: &'static str,
        items: &'static [(i32, &'static str)],
        description: &'static str,
        get: fn(&P, Ix) -> i32,
        set: fn(&mut P, Ix, i32) -> Result<(), String>,
    ) -> Self {
        Self::new(name, "", description, Access::Selection { items, get, set })
    }
    /// A fixed Boolean parameter.
    pub fn boolean(name: &'static str, description: &'static str, at: fn(&mut P, Ix) -> &mut bool) -> Self {
        Self::new(name, "", description, Access::Boolean(at))
    }
    /// `[min, max]` of a Real.
    pub fn range(mut self, min: f64, max: f64) -> Self {
        (self.min, self.max) = (Some(min), Some(max));
        self
    }
    /// `[min, +inf)` of a Real.
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    /// One unit per inner index (the row's group must not count more).
    pub fn units(mut self, per_index: &'static [&'static str]) -> Self {
        self.units = Some(per_index);
        self
    }
    /// Settable between communication steps.
    pub fn tunable(mut self) -> Self {
        self.tunable = true;
        self
    }
}

/// Rows repeated for each inner index `0..count`.
pub struct Group<P> {
    pub count: usize,
    pub rows: Vec<Param<P>>,
}

/// Groups repeated for each outer index `0..outer`.
pub struct Section<P> {
    pub outer: usize,
    pub groups: Vec<Group<P>>,
}

impl<P> Section<P> {
    /// A section declared once (outer index 0).
    pub fn once(groups: Vec<Group<P>>) -> Self {
        Section { outer: 1, groups }
    }
}

impl<P> Group<P> {
    /// Rows declared once (inner index 0).
    pub fn once(rows: Vec<Param<P>>) -> Self {
        Group { count: 1, rows }
    }
}

/// The declared parameters: each one's accessor, index, value-store slot and name.
pub struct Bound<P> {
    entries: Vec<(Access<P>, Ix, usize, String)>,
}

impl<P> Default for Bound<P> {
    fn default() -> Self {
        Bound { entries: Vec::new() }
    }
}

/// `template` with every `{key}` replaced by `subst(key, ix)` (kept as written if `None`).
pub fn expand(template: &str, ix: Ix, subst: &dyn Fn(&str, Ix) -> Option<String>) -> String {
    let mut out = String::with_capacity(template.len() + 16);
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match after.find('}').and_then(|close| subst(&after[..close], ix).map(|v| (close, v))) {
            Some((close, v)) => {
                out.push_str(&v);
                rest = &after[close + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

impl<P> Group<P> {
    /// Declare the group's rows once, at index `ix` (for rows that sit between variables of
    /// another kind, e.g. per link before that link's outputs).
    pub fn declare_at(&self, t: &mut TableBuilder, defaults: &mut P, subst: &dyn Fn(&str, Ix) -> Option<String>, bound: &mut Bound<P>, ix: Ix) {
        for row in &self.rows {
            declare_row(t, row, ix, defaults, subst, bound);
        }
    }
}

impl<P> Section<P> {
    /// Declare every row of the section into `t`, in order, with its start value read
    /// from `defaults`; remember the slots in `bound`.
    pub fn declare(&self, t: &mut TableBuilder, defaults: &mut P, subst: &dyn Fn(&str, Ix) -> Option<String>, bound: &mut Bound<P>) {
        for o in 0..self.outer {
            for g in &self.groups {
                for i in 0..g.count {
                    for row in &g.rows {
                        declare_row(t, row, [o, i], defaults, subst, bound);
                    }
                }
            }
        }
    }
}

fn declare_row<P>(t: &mut TableBuilder, row: &Param<P>, ix: Ix, d: &mut P, subst: &dyn Fn(&str, Ix) -> Option<String>, bound: &mut Bound<P>) {
    let name = expand(row.name, ix, subst);
    let desc = expand(row.description, ix, subst);
    let slot = match row.access {
        Access::Real(at) => real(t, row, ix, &name, *at(d, ix), &desc),
        Access::RealWith { get, .. } => real(t, row, ix, &name, get(d, ix), &desc),
        Access::Integer { min, max, get, .. } => {
            let Integer(s) = t.integer_parameter(&name, get(d, ix), min, max, &desc);
            s
        }
        Access::Selection { items, get, .. } => {
            let Integer(s) = t.selection_parameter(&name, get(d, ix), items, &desc);
            s
        }
        Access::Boolean(at) => {
            let Boolean(s) = t.boolean_parameter(&name, *at(d, ix), &desc);
            s
        }
    };
    bound.entries.push((row.access, ix, slot, name));
}

fn real<P>(t: &mut TableBuilder, row: &Param<P>, ix: Ix, name: &str, start: f64, desc: &str) -> usize {
    let unit = row.units.and_then(|u| u.get(ix[1]).copied()).unwrap_or(row.unit);
    let Real(s) = if row.tunable { t.tunable(name, start, unit, desc) } else { t.parameter(name, start, unit, desc) };
    if row.min.is_some() || row.max.is_some() {
        t.range(row.min, row.max);
    }
    s
}

impl<P> Bound<P> {
    /// Write every declared parameter's value from the store into `p`; an `Err` names the
    /// variable.
    pub fn apply(&self, v: &ValueStore, p: &mut P) -> Result<(), String> {
        for (access, ix, slot, name) in &self.entries {
            let (ix, slot) = (*ix, *slot);
            match *access {
                Access::Real(at) => *at(p, ix) = v.real(Real(slot)),
                Access::RealWith { set, .. } => set(p, ix, v.real(Real(slot))),
                Access::Integer { set, .. } | Access::Selection { set, .. } => set(p, ix, v.integer(Integer(slot))).map_err(|e| format!("{name}: {e}"))?,
                Access::Boolean(at) => *at(p, ix) = v.boolean(Boolean(slot)),
            }
        }
        Ok(())
    }

    /// The declared names, in declaration order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.entries.iter().map(|e| e.3.as_str())
    }

    /// Number of declared parameters.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::TypeSpec;
    use hydroarm_fmi2_schema::Variability;

    #[derive(Clone, Debug, PartialEq)]
    struct Arm {
        r: f64,
        len: Vec<f64>,
    }
    #[derive(Clone, Debug, PartialEq)]
    struct P {
        arms: Vec<Arm>,
        bandwidth: f64,
        on: bool,
        mode: u8,
        gust: f64,
    }

    fn defaults() -> P {
        P { arms: vec![Arm { r: 0.1, len: vec![1.0, 2.0] }, Arm { r: 0.2, len: vec![3.0, 4.0] }], bandwidth: f64::INFINITY, on: true, mode: 2, gust: 0.5 }
    }

    const MODES: &[(i32, &str)] = &[(1, "fixed"), (2, "free")];

    fn sections() -> Vec<Section<P>> {
        vec![
            Section {
                outer: 2,
                groups: vec![
                    Group::once(vec![Param::<P>::real("{arm}.r", "m", "Shoulder of the {side} arm", |p, ix| &mut p.arms[ix[0]].r)]),
                    Group { count: 2, rows: vec![Param::<P>::real("{arm}.link[{i}].L", "m", "Length of link {i} of the {side} arm", |p, ix| &mut p.arms[ix[0]].len[ix[1]]).min(0.0)] },
                ],
            },
            Section::once(vec![Group::once(vec![
                Param::<P>::real_with("bw", "Hz", "0 = {ideal}", |p, _| if p.bandwidth.is_finite() { p.bandwidth } else { 0.0 }, |p, _, x| p.bandwidth = if x == 0.0 { f64::INFINITY } else { x }),
                Param::<P>::boolean("on", "Switch", |p, _| &mut p.on),
                Param::<P>::selection("mode", MODES, "Mode", |p, _| p.mode as i32, |p, _, m| {
                    p.mode = u8::try_from(m).ok().filter(|m| (1..=2).contains(m)).ok_or_else(|| format!("{m} is not a mode"))?;
                    Ok(())
                }),
                Param::<P>::real("gust", "m/s", "Gust", |p, _| &mut p.gust).range(-1.0, 1.0).tunable(),
            ])]),
            Section::once(vec![Group { count: 2, rows: vec![Param::<P>::real("k{i}", "", "Stiffness {i}", |p, ix| &mut p.arms[0].len[ix[1]]).units(&["N/m", "N.m/rad"])] }]),
        ]
    }

    fn subst(key: &str, ix: Ix) -> Option<String> {
        match key {
            "arm" => Some(["arm_left", "arm_right"][ix[0]].into()),
            "side" => Some(["left", "right"][ix[0]].into()),
            "i" => Some((ix[1] + 1).to_string()),
            _ => None,
        }
    }

    fn declared() -> (crate::VariableTable, Bound<P>) {
        let mut t = TableBuilder::new();
        let mut bound = Bound::default();
        for s in sections() {
            s.declare(&mut t, &mut defaults(), &subst, &mut bound);
        }
        (t.finish(), bound)
    }

    /// The expansion order, names, descriptions, ranges and start values, written out by hand.
    #[test]
    fn rows_expand_in_order_with_their_start_values() {
        let (table, bound) = declared();
        let names: Vec<&str> = bound.names().collect();
        assert_eq!(
            names,
            ["arm_left.r", "arm_left.link[1].L", "arm_left.link[2].L", "arm_right.r", "arm_right.link[1].L", "arm_right.link[2].L", "bw", "on", "mode", "gust", "k1", "k2"]
        );
        let v = |n: &str| table.by_name(n).unwrap().1.clone();
        assert_eq!(v("arm_right.link[2].L").description, "Length of link 2 of the right arm");
        assert_eq!(v("arm_right.link[2].L").ty, TypeSpec::Real { start: Some(4.0), unit: Some("m"), min: Some(0.0), max: None });
        assert_eq!(v("bw").description, "0 = {ideal}", "an unknown key stays as written");
        assert_eq!(v("bw").ty, TypeSpec::Real { start: Some(0.0), unit: Some("Hz"), min: None, max: None });
        assert_eq!(v("mode").description, "Mode: 1 = fixed, 2 = free");
        assert_eq!(v("mode").ty, TypeSpec::Integer { start: Some(2), min: Some(1), max: Some(2) });
        assert_eq!(v("gust").variability, Variability::Tunable);
        assert_eq!(v("on").variability, Variability::Fixed);
        assert_eq!(v("k2").ty, TypeSpec::Real { start: Some(2.0), unit: Some("N.m/rad"), min: None, max: None });
    }

    /// Start values map back onto the defaults; changed values land in their fields.
    #[test]
    fn the_store_maps_onto_the_parameters() {
        let (table, bound) = declared();
        let mut store = table.start_values();
        let mut p = defaults();
        p.arms[1].len[0] = -7.0;
        bound.apply(&store, &mut p).unwrap();
        assert_eq!(p, defaults());
        store.set_real(Real(table.by_name("arm_right.link[1].L").unwrap().1.slot), 9.0);
        store.set_real(Real(table.by_name("bw").unwrap().1.slot), 50.0);
        store.set_boolean(Boolean(table.by_name("on").unwrap().1.slot), false);
        bound.apply(&store, &mut p).unwrap();
        assert_eq!((p.arms[1].len.clone(), p.bandwidth, p.on, p.arms[0].clone()), (vec![9.0, 4.0], 50.0, false, defaults().arms[0].clone()));
        store.set_integer(Integer(table.by_name("mode").unwrap().1.slot), 7);
        assert_eq!(bound.apply(&store, &mut p).unwrap_err(), "mode: 7 is not a mode");
    }

    #[test]
    fn expand_replaces_known_keys_only() {
        assert_eq!(expand("{arm}.q[{i}] {x} {", [1, 2], &subst), "arm_right.q[3] {x} {");
    }
}
