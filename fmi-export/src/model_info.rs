//! Model-level facts for `modelDescription.xml`: names, default experiment,
//! log categories and unit definitions.

/// The log categories the layer itself uses; [`ModelInfo::new`] declares them.
pub const LAYER_LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Messages with status fmi2Warning"),
    ("logStatusDiscard", "Messages with status fmi2Discard"),
    ("logStatusError", "Messages with status fmi2Error"),
    ("logStatusFatal", "Messages with status fmi2Fatal"),
    (
        "logCalls",
        "Every call of an FMI function, with its arguments",
    ),
    ("logAll", "All messages"),
];

/// `<Category>` of `<LogCategories>`.
#[derive(Clone, Debug, PartialEq)]
pub struct LogCategory {
    pub name: String,
    pub description: String,
}

/// `<DefaultExperiment>`.
#[derive(Clone, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// SI base-unit exponents plus `factor`/`offset` (`<BaseUnit>`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit {
            kg: 0,
            m: 0,
            s: 0,
            a: 0,
            k: 0,
            mol: 0,
            cd: 0,
            rad: 0,
            factor: 1.0,
            offset: 0.0,
        }
    }
}

impl BaseUnit {
    pub fn is_default(&self) -> bool {
        *self == BaseUnit::default()
    }
}

/// `<DisplayUnit>`: `display = factor * value + offset`.
#[derive(Clone, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// `<Unit>` of `<UnitDefinitions>`.
///
/// ```
/// use fmi_export::Unit;
/// let rad_s = Unit::new("rad/s").rad(1).s(-1).display("deg/s", 57.29577951308232, 0.0);
/// assert_eq!(rad_s.base.s, -1);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    pub name: String,
    pub base: BaseUnit,
    pub display_units: Vec<DisplayUnit>,
}

impl Unit {
    pub fn new(name: impl Into<String>) -> Self {
        Unit {
            name: name.into(),
            base: BaseUnit::default(),
            display_units: Vec::new(),
        }
    }
    pub fn kg(mut self, e: i32) -> Self {
        self.base.kg = e;
        self
    }
    pub fn m(mut self, e: i32) -> Self {
        self.base.m = e;
        self
    }
    pub fn s(mut self, e: i32) -> Self {
        self.base.s = e;
        self
    }
    pub fn ampere(mut self, e: i32) -> Self {
        self.base.a = e;
        self
    }
    pub fn kelvin(mut self, e: i32) -> Self {
        self.base.k = e;
        self
    }
    pub fn mol(mut self, e: i32) -> Self {
        self.base.mol = e;
        self
    }
    pub fn cd(mut self, e: i32) -> Self {
        self.base.cd = e;
        self
    }
    pub fn rad(mut self, e: i32) -> Self {
        self.base.rad = e;
        self
    }
    /// `value_in_base_units = factor * value + offset`.
    pub fn factor_offset(mut self, factor: f64, offset: f64) -> Self {
        self.base.factor = factor;
        self.base.offset = offset;
        self
    }
    pub fn display(mut self, name: impl Into<String>, factor: f64, offset: f64) -> Self {
        self.display_units.push(DisplayUnit {
            name: name.into(),
            factor,
            offset,
        });
        self
    }
}

/// One item of an [`EnumType`].
#[derive(Clone, Debug, PartialEq)]
pub struct EnumItem {
    pub name: String,
    pub value: i32,
    pub description: String,
}

/// `<SimpleType><Enumeration>` of `<TypeDefinitions>`: a named list of
/// choices that tools show by name.
///
/// ```
/// use fmi_export::EnumType;
/// let t = EnumType::new("Mode", "Operating mode").item("off", 0, "Switched off").item("on", 1, "Running");
/// assert_eq!(t.item_name(1), Some("on"));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    pub name: String,
    pub description: String,
    pub items: Vec<EnumItem>,
}

impl EnumType {
    pub fn new(name: impl Into<String>, description: impl Into<String>) -> Self {
        EnumType {
            name: name.into(),
            description: description.into(),
            items: Vec::new(),
        }
    }
    pub fn item(
        mut self,
        name: impl Into<String>,
        value: i32,
        description: impl Into<String>,
    ) -> Self {
        self.items.push(EnumItem {
            name: name.into(),
            value,
            description: description.into(),
        });
        self
    }
    /// The name of the item with `value`.
    pub fn item_name(&self, value: i32) -> Option<&str> {
        self.items
            .iter()
            .find(|i| i.value == value)
            .map(|i| i.name.as_str())
    }
    /// `"0 a, 1 b"`, for messages.
    pub fn describe_items(&self) -> String {
        self.items
            .iter()
            .map(|i| format!("{} {}", i.value, i.name))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// A group of variables a system tool connects in one go (FMI 3.0's
/// `terminalsAndIcons.xml`; FMI 2.0 has none): terminals of the same
/// `kind` on two FMUs plug together member by member name.
#[derive(Clone, Debug, PartialEq)]
pub struct Terminal {
    pub name: String,
    /// `terminalKind`: what plugs into what (`_CableRobot.Sensors`).
    pub kind: String,
    pub description: String,
    /// Variable names (also the member names).
    pub members: Vec<String>,
}

impl Terminal {
    pub fn new(
        name: impl Into<String>,
        kind: impl Into<String>,
        description: impl Into<String>,
    ) -> Self {
        Terminal {
            name: name.into(),
            kind: kind.into(),
            description: description.into(),
            members: Vec::new(),
        }
    }
    pub fn members<S: Into<String>>(mut self, names: impl IntoIterator<Item = S>) -> Self {
        self.members.extend(names.into_iter().map(Into::into));
        self
    }
}

/// Everything about the model that is not a variable.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    pub model_name: String,
    /// Also the shared library's file name (`<modelIdentifier>.so`).
    pub model_identifier: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: String,
    pub default_experiment: Option<DefaultExperiment>,
    pub log_categories: Vec<LogCategory>,
    pub unit_definitions: Vec<Unit>,
    pub type_definitions: Vec<EnumType>,
    /// FMI 3.0 only.
    pub terminals: Vec<Terminal>,
}

impl ModelInfo {
    /// A model with the layer's log categories and no units.
    pub fn new(model_name: impl Into<String>, model_identifier: impl Into<String>) -> Self {
        ModelInfo {
            model_name: model_name.into(),
            model_identifier: model_identifier.into(),
            description: None,
            author: None,
            version: None,
            copyright: None,
            license: None,
            generation_tool: format!("fmi-export {}", env!("CARGO_PKG_VERSION")),
            default_experiment: None,
            log_categories: LAYER_LOG_CATEGORIES
                .iter()
                .map(|(n, d)| LogCategory {
                    name: (*n).to_owned(),
                    description: (*d).to_owned(),
                })
                .collect(),
            unit_definitions: Vec::new(),
            type_definitions: Vec::new(),
            terminals: Vec::new(),
        }
    }
    pub fn describe(mut self, text: impl Into<String>) -> Self {
        self.description = Some(text.into());
        self
    }
    pub fn author(mut self, a: impl Into<String>) -> Self {
        self.author = Some(a.into());
        self
    }
    pub fn version(mut self, v: impl Into<String>) -> Self {
        self.version = Some(v.into());
        self
    }
    pub fn copyright(mut self, c: impl Into<String>) -> Self {
        self.copyright = Some(c.into());
        self
    }
    pub fn license(mut self, l: impl Into<String>) -> Self {
        self.license = Some(l.into());
        self
    }
    pub fn generation_tool(mut self, g: impl Into<String>) -> Self {
        self.generation_tool = g.into();
        self
    }
    /// `<DefaultExperiment startTime stopTime tolerance stepSize>`.
    pub fn default_experiment(
        mut self,
        start_time: f64,
        stop_time: Option<f64>,
        tolerance: Option<f64>,
        step_size: Option<f64>,
    ) -> Self {
        self.default_experiment = Some(DefaultExperiment {
            start_time,
            stop_time,
            tolerance,
            step_size,
        });
        self
    }
    /// Adds a log category (in addition to the layer's own).
    pub fn log_category(mut self, name: impl Into<String>, description: impl Into<String>) -> Self {
        self.log_categories.push(LogCategory {
            name: name.into(),
            description: description.into(),
        });
        self
    }
    pub fn unit(mut self, u: Unit) -> Self {
        self.unit_definitions.push(u);
        self
    }
    pub fn units(mut self, us: impl IntoIterator<Item = Unit>) -> Self {
        self.unit_definitions.extend(us);
        self
    }
    /// Adds an enumeration type for [`crate::variables::enumeration`] variables.
    pub fn enumeration_type(mut self, t: EnumType) -> Self {
        self.type_definitions.push(t);
        self
    }
    /// Adds a terminal (FMI 3.0's `terminalsAndIcons.xml`).
    pub fn terminal(mut self, t: Terminal) -> Self {
        self.terminals.push(t);
        self
    }
    /// The enumeration type named `name`.
    pub fn enum_type(&self, name: &str) -> Option<&EnumType> {
        self.type_definitions.iter().find(|t| t.name == name)
    }
}
