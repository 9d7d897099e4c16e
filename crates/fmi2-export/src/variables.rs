//! The variable table of a model: one declaration per FMI variable, from which the FMU both
//! dispatches value references and writes `modelDescription.xml`.

use hydroarm_fmi2_schema::{Causality, Initial, Variability};

/// The FMI base type of a variable, and the slot array of [`ValueStore`] that holds it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

/// Type-specific attributes and start value of a declared variable.
#[derive(Clone, Debug, PartialEq)]
pub enum TypeSpec {
    Real { start: Option<f64>, unit: Option<&'static str>, min: Option<f64>, max: Option<f64> },
    Integer { start: Option<i32>, min: Option<i32>, max: Option<i32> },
    /// An Integer-valued enumeration whose items are defined under TypeDefinitions.
    Enumeration { start: Option<i32>, declared_type: &'static str },
    Boolean { start: Option<bool> },
    String { start: Option<String> },
}

impl TypeSpec {
    pub fn base_type(&self) -> BaseType {
        match self {
            TypeSpec::Real { .. } => BaseType::Real,
            TypeSpec::Integer { .. } | TypeSpec::Enumeration { .. } => BaseType::Integer,
            TypeSpec::Boolean { .. } => BaseType::Boolean,
            TypeSpec::String { .. } => BaseType::String,
        }
    }
}

/// What an output (or calculated parameter) depends on, for `<ModelStructure>`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Dependencies {
    /// Inputs with direct feedthrough to this output during a communication step.
    pub inputs: Vec<VarId>,
    /// Knowns it depends on in initialization mode (`<InitialUnknowns>`).
    pub initial: InitialDependencies,
}

/// The knowns an initial unknown depends on (standard 2.2.8: inputs and variables with
/// `initial="exact"`, i.e. the parameters here).
#[derive(Clone, Debug, Default, PartialEq)]
pub enum InitialDependencies {
    /// Every known, inputs included: no `dependencies` attribute.
    #[default]
    AllKnowns,
    /// Every parameter and these inputs (none: the value at initialization follows from
    /// parameters and start values only).
    ParametersAnd(Vec<VarId>),
}

impl InitialDependencies {
    /// `AllKnowns` becomes "parameters only"; an explicit list stays.
    pub fn into_parameters_only(self) -> Self {
        match self {
            InitialDependencies::AllKnowns => InitialDependencies::ParametersAnd(Vec::new()),
            d => d,
        }
    }
}

/// The position of a variable in the table; also its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarId(pub u32);

/// One declared FMI scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub struct VariableSpec {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub ty: TypeSpec,
    pub dependencies: Dependencies,
    /// Index of the value in its [`ValueStore`] array.
    pub slot: usize,
}

impl VariableSpec {
    /// Settable before initialization: non-constant with `initial` exact or approx, or inputs.
    pub fn settable_before_initialization(&self) -> bool {
        let initial = self
            .initial
            .or_else(|| hydroarm_fmi2_schema::default_initial(self.causality, self.variability));
        self.causality == Causality::Input
            || (self.variability != Variability::Constant
                && matches!(initial, Some(Initial::Exact | Initial::Approx)))
    }
    /// Settable at a communication point: inputs and tunable parameters.
    pub fn settable_during_simulation(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// The current values of all variables, one array per base type, indexed by `slot`.
#[derive(Debug, Default, PartialEq)]
pub struct ValueStore {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
    pub strings: Vec<String>,
}

impl Clone for ValueStore {
    fn clone(&self) -> Self {
        ValueStore { reals: self.reals.clone(), integers: self.integers.clone(), booleans: self.booleans.clone(), strings: self.strings.clone() }
    }

    /// Reuses the buffers of `self` (FMU states overwritten at every communication point).
    fn clone_from(&mut self, source: &Self) {
        self.reals.clone_from(&source.reals);
        self.integers.clone_from(&source.integers);
        self.booleans.clone_from(&source.booleans);
        self.strings.clone_from(&source.strings);
    }
}

/// A typed handle to a Real variable's slot, for fast access from model code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Real(pub usize);
/// A typed handle to an Integer (or enumeration) variable's slot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Integer(pub usize);
/// A typed handle to a Boolean variable's slot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Boolean(pub usize);

impl ValueStore {
    pub fn real(&self, h: Real) -> f64 {
        self.reals[h.0]
    }
    pub fn set_real(&mut self, h: Real, v: f64) {
        self.reals[h.0] = v;
    }
    pub fn integer(&self, h: Integer) -> i32 {
        self.integers[h.0]
    }
    pub fn set_integer(&mut self, h: Integer, v: i32) {
        self.integers[h.0] = v;
    }
    pub fn boolean(&self, h: Boolean) -> bool {
        self.booleans[h.0]
    }
    pub fn set_boolean(&mut self, h: Boolean, v: bool) {
        self.booleans[h.0] = v;
    }
}

/// Builds a variable table. Each method appends one variable and returns its handle;
/// value references are assigned in declaration order, unique across all types.
#[derive(Debug, Default)]
pub struct TableBuilder {
    vars: Vec<VariableSpec>,
    counts: [usize; 4],
}

/// A finished variable table.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VariableTable {
    pub vars: Vec<VariableSpec>,
}

impl VariableTable {
    /// The store filled with start values (zero/false/empty where no start is given).
    pub fn start_values(&self) -> ValueStore {
        let mut s = ValueStore::default();
        for v in &self.vars {
            match &v.ty {
                TypeSpec::Real { start, .. } => s.reals.push(start.unwrap_or(0.0)),
                TypeSpec::Integer { start, .. } | TypeSpec::Enumeration { start, .. } => {
                    s.integers.push(start.unwrap_or(0))
                }
                TypeSpec::Boolean { start } => s.booleans.push(start.unwrap_or(false)),
                TypeSpec::String { start } => s.strings.push(start.clone().unwrap_or_default()),
            }
        }
        s
    }
    pub fn get(&self, vr: u32) -> Option<&VariableSpec> {
        self.vars.get(vr as usize)
    }
    /// Value references of every Real output, in table order.
    pub fn real_outputs(&self) -> Vec<u32> {
        let real_output = |v: &VariableSpec| v.causality == Causality::Output && v.ty.base_type() == BaseType::Real;
        self.vars.iter().enumerate().filter(|(_, v)| real_output(v)).map(|(i, _)| i as u32).collect()
    }
    pub fn by_name(&self, name: &str) -> Option<(VarId, &VariableSpec)> {
        self.vars.iter().enumerate().find(|(_, v)| v.name == name).map(|(i, v)| (VarId(i as u32), v))
    }
}

impl TableBuilder {
    pub fn new() -> Self {
        Self::default()
    }

    /// Append a variable of any legal kind; the general form behind the shortcuts below.
    pub fn add(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        ty: TypeSpec,
        dependencies: Dependencies,
    ) -> (VarId, usize) {
        let k = ty.base_type() as usize;
        let slot = self.counts[k];
        self.counts[k] += 1;
        let id = VarId(self.vars.len() as u32);
        self.vars.push(VariableSpec {
            name: name.into(),
            description: description.into(),
            causality,
            variability,
            initial,
            ty,
            dependencies,
            slot,
        });
        (id, slot)
    }

    fn real(&mut self, name: &str, desc: &str, c: Causality, v: Variability, start: Option<f64>, unit: &'static str, deps: Dependencies) -> (VarId, Real) {
        let unit = (!unit.is_empty()).then_some(unit);
        let (id, slot) = self.add(name, desc, c, v, None, TypeSpec::Real { start, unit, min: None, max: None }, deps);
        (id, Real(slot))
    }

    /// A Real parameter fixed at initialization. `unit` "" means dimensionless.
    pub fn parameter(&mut self, name: &str, start: f64, unit: &'static str, desc: &str) -> Real {
        self.real(name, desc, Causality::Parameter, Variability::Fixed, Some(start), unit, Dependencies::default()).1
    }
    /// A Real parameter that may also be changed between communication steps.
    pub fn tunable(&mut self, name: &str, start: f64, unit: &'static str, desc: &str) -> Real {
        self.real(name, desc, Causality::Parameter, Variability::Tunable, Some(start), unit, Dependencies::default()).1
    }
    /// Set `[min, max]` on the Real variable declared last.
    pub fn range(&mut self, min: Option<f64>, max: Option<f64>) -> &mut Self {
        if let Some(VariableSpec { ty: TypeSpec::Real { min: lo, max: hi, .. }, .. }) = self.vars.last_mut() {
            *lo = min;
            *hi = max;
        }
        self
    }
    /// A continuous Real input.
    pub fn input(&mut self, name: &str, start: f64, unit: &'static str, desc: &str) -> (VarId, Real) {
        self.real(name, desc, Causality::Input, Variability::Continuous, Some(start), unit, Dependencies::default())
    }
    /// A continuous Real output without direct feedthrough.
    pub fn output(&mut self, name: &str, unit: &'static str, desc: &str) -> Real {
        self.output_with(name, unit, desc, Dependencies::default())
    }
    /// A continuous Real output with explicit dependencies.
    pub fn output_with(&mut self, name: &str, unit: &'static str, desc: &str, deps: Dependencies) -> Real {
        self.real(name, desc, Causality::Output, Variability::Continuous, None, unit, deps).1
    }
    /// A discrete Boolean output.
    pub fn boolean_output(&mut self, name: &str, desc: &str) -> Boolean {
        let (_, slot) = self.add(name, desc, Causality::Output, Variability::Discrete, None, TypeSpec::Boolean { start: None }, Dependencies::default());
        Boolean(slot)
    }
    /// A fixed Integer parameter with a range.
    pub fn integer_parameter(&mut self, name: &str, start: i32, min: i32, max: i32, desc: &str) -> Integer {
        let ty = TypeSpec::Integer { start: Some(start), min: Some(min), max: Some(max) };
        let (_, slot) = self.add(name, desc, Causality::Parameter, Variability::Fixed, None, ty, Dependencies::default());
        Integer(slot)
    }
    /// A fixed enumeration parameter of a type declared in the interface.
    pub fn enumeration_parameter(&mut self, name: &str, declared_type: &'static str, start: i32, desc: &str) -> Integer {
        let ty = TypeSpec::Enumeration { start: Some(start), declared_type };
        let (_, slot) = self.add(name, desc, Causality::Parameter, Variability::Fixed, None, ty, Dependencies::default());
        Integer(slot)
    }
    /// A fixed Integer parameter that selects one of `items` (value, name): `min`/`max` span
    /// the item values and the description ends with the list, `"{desc}: 1 = a, 2 = b"`.
    /// An Integer rather than an Enumeration because not every master handles FMI 2.0
    /// enumerations (OSP libcosim ignores them); the C header turns the list into constants.
    pub fn selection_parameter(&mut self, name: &str, start: i32, items: &[(i32, &str)], desc: &str) -> Integer {
        let ty = selection_type(Some(start), items);
        let (_, slot) = self.add(name, selection_description(desc, items), Causality::Parameter, Variability::Fixed, None, ty, Dependencies::default());
        Integer(slot)
    }
    /// A discrete Integer output taking one of `items`, described like
    /// [`TableBuilder::selection_parameter`].
    pub fn selection_output(&mut self, name: &str, items: &[(i32, &str)], desc: &str) -> Integer {
        let ty = selection_type(None, items);
        let (_, slot) = self.add(name, selection_description(desc, items), Causality::Output, Variability::Discrete, None, ty, Dependencies::default());
        Integer(slot)
    }
    /// A fixed Boolean parameter.
    pub fn boolean_parameter(&mut self, name: &str, start: bool, desc: &str) -> Boolean {
        let (_, slot) = self.add(name, desc, Causality::Parameter, Variability::Fixed, None, TypeSpec::Boolean { start: Some(start) }, Dependencies::default());
        Boolean(slot)
    }

    /// Declare the initial dependencies of every output declared so far.
    pub fn initial_dependencies(&mut self, of: impl Fn(&VariableSpec) -> InitialDependencies) {
        for v in self.vars.iter_mut().filter(|v| v.causality == Causality::Output) {
            v.dependencies.initial = of(v);
        }
    }

    /// Ids of the inputs declared so far.
    pub fn inputs(&self) -> Vec<VarId> {
        self.vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Input).map(|(i, _)| VarId(i as u32)).collect()
    }

    pub fn finish(self) -> VariableTable {
        VariableTable { vars: self.vars }
    }
}

fn selection_type(start: Option<i32>, items: &[(i32, &str)]) -> TypeSpec {
    assert!(!items.is_empty(), "a selection needs items");
    assert!(
        items.iter().all(|(_, n)| n.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_')),
        "item names are lower-case identifiers (they become C constants)"
    );
    let min = items.iter().map(|i| i.0).min();
    let max = items.iter().map(|i| i.0).max();
    TypeSpec::Integer { start, min, max }
}

/// `"{desc}: 1 = a, 2 = b"`; [`selection_items`] reads the list back.
pub fn selection_description(desc: &str, items: &[(i32, &str)]) -> String {
    let list: Vec<String> = items.iter().map(|(v, n)| format!("{v} = {n}")).collect();
    format!("{desc}: {}", list.join(", "))
}

/// The items of a description written by [`selection_description`], or `None`.
pub fn selection_items(description: &str) -> Option<Vec<(i32, String)>> {
    let (_, list) = description.rsplit_once(": ")?;
    list.split(", ")
        .map(|item| {
            let (v, n) = item.split_once(" = ")?;
            let ok = !n.is_empty() && n.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_');
            Some((v.parse().ok()?, n.to_string())).filter(|_| ok)
        })
        .collect()
}
