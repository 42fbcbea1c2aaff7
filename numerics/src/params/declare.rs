//! [`parameters!`](crate::parameters): a parameter struct and its table
//! from one declaration per field.

/// A fixed-length array of reals, as an array field holds it.
pub trait RealArray {
    const LEN: usize;
}

impl<const N: usize> RealArray for [f64; N] {
    const LEN: usize = N;
}

/// Declares a struct of parameters with `Clone`, `Default`, serde,
/// [`Fields`](crate::params::Fields) and the [`FieldId`](crate::params::FieldId)
/// of every field as an associated constant of the field's name
/// (`Config::ts`), one declaration per field (`#[derive(Copy)]` among the
/// struct's attributes makes it `Copy`):
///
/// - `x: "name", "unit", Rule, default, "description";` a real (short form),
///   optionally with `, range(min, max)` after the description;
/// - `x: f64 = real("name", "unit", Rule, default, "description");` the same,
///   optionally with `, range(min, max)` after the description;
/// - `x: [f64; N] = reals("name", "unit", Rule, default, "description");`
///   an array (rule and optional range per element);
/// - `x: usize = integer("name", default, "description");` any integer
///   type, optionally with `, range(min, max)`;
/// - `x: i32 = seed("name", default, "description");` a seed: any bit
///   pattern;
/// - `x: bool = boolean("name", default, "description");`
/// - `x: Kind = choice("name", default, "description");` a
///   [`Choice`](crate::params::Choice) declared with [`choice!`](crate::choice);
/// - `x: Group = group("note");` a nested parameter struct, `note` appended
///   to its descriptions (`""`: none);
/// - `x: T = internal(default);` a field of the struct that is not a
///   parameter (not in the table).
///
/// Descriptions may name an item of a choice field as `{field:item}`; a
/// table renders it as the item is set (its code, or its name).
#[macro_export]
macro_rules! parameters {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $($body:tt)*
        }
    ) => {
        $crate::parameters!(@munch [$(#[$meta])*] [$vis] $name [] [] $($body)*);
    };
    (@munch $m:tt $v:tt $name:ident [$($t:tt)*] [$($i:tt)*]
        $(#[$fm:meta])* $f:ident : $pname:literal, $unit:literal, $rule:ident, $default:expr, $desc:literal;
        $($rest:tt)*
    ) => {
        $crate::parameters!(@munch $m $v $name
            [$($t)* {[$(#[$fm])*] $f (f64) real($pname, $unit, $rule, $default, $desc)}]
            [$($i)*] $($rest)*);
    };
    (@munch $m:tt $v:tt $name:ident [$($t:tt)*] [$($i:tt)*]
        $(#[$fm:meta])* $f:ident : $pname:literal, $unit:literal, $rule:ident, $default:expr, $desc:literal, range($lo:expr, $hi:expr);
        $($rest:tt)*
    ) => {
        $crate::parameters!(@munch $m $v $name
            [$($t)* {[$(#[$fm])*] $f (f64) real($pname, $unit, $rule, $default, $desc, range($lo, $hi))}]
            [$($i)*] $($rest)*);
    };
    (@munch $m:tt $v:tt $name:ident [$($t:tt)*] [$($i:tt)*]
        $(#[$fm:meta])* $f:ident : $ty:ty = internal($default:expr);
        $($rest:tt)*
    ) => {
        $crate::parameters!(@munch $m $v $name
            [$($t)*]
            [$($i)* {[$(#[$fm])*] $f ($ty) $default}] $($rest)*);
    };
    (@munch $m:tt $v:tt $name:ident [$($t:tt)*] [$($i:tt)*]
        $(#[$fm:meta])* $f:ident : $ty:ty = $kind:ident ($($args:tt)*);
        $($rest:tt)*
    ) => {
        $crate::parameters!(@munch $m $v $name
            [$($t)* {[$(#[$fm])*] $f ($ty) $kind($($args)*)}]
            [$($i)*] $($rest)*);
    };
    (@munch [$($m:tt)*] [$vis:vis] $name:ident
        [$( {[$($fm:tt)*] $f:ident ($ty:ty) $kind:ident ($($args:tt)*)} )*]
        [$( {[$($im:tt)*] $if:ident ($ity:ty) $idef:expr} )*]
    ) => {
        $($m)*
        #[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
        $vis struct $name {
            $( $($fm)* pub $f: $ty, )*
            $( $($im)* pub $if: $ity, )*
        }

        impl Default for $name {
            fn default() -> Self {
                Self {
                    $( $f: $crate::__param_default!($kind($($args)*)), )*
                    $( $if: $idef, )*
                }
            }
        }

        impl $crate::params::Fields for $name {
            const FIELDS: &'static [$crate::params::Meta] =
                &[ $( $crate::__param_meta!(($ty) $kind($($args)*)), )* ];
            const ACCESS: &'static [$crate::params::Access<Self>] =
                &[ $( $crate::__param_access!($kind $f), )* ];
        }

        // Ids of fields that code names; not every field is named.
        #[allow(non_upper_case_globals, dead_code)]
        impl $name {
            $crate::__param_ids!([] $($f)*);
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __param_default {
    (real($n:literal, $u:literal, $r:ident, $d:expr, $desc:literal $(, range($lo:expr, $hi:expr))?)) => {
        $d
    };
    (reals($n:literal, $u:literal, $r:ident, $d:expr, $desc:literal $(, range($lo:expr, $hi:expr))?)) => {
        $d
    };
    (integer($n:literal, $d:expr, $desc:literal $(, range($lo:expr, $hi:expr))?)) => {
        $d
    };
    (seed($n:literal, $d:expr, $desc:literal)) => {
        $d
    };
    (boolean($n:literal, $d:expr, $desc:literal)) => {
        $d
    };
    (choice($n:literal, $d:expr, $desc:literal)) => {
        $d
    };
    (group($note:literal)) => {
        Default::default()
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __param_range {
    () => {
        None
    };
    ($lo:expr, $hi:expr) => {
        Some($crate::params::Range { min: $lo, max: $hi })
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __param_meta {
    (($ty:ty) real($n:literal, $u:literal, $r:ident, $d:expr, $desc:literal $(, range($lo:expr, $hi:expr))?)) => {
        $crate::params::Meta {
            name: $n,
            description: $desc,
            spec: $crate::params::Spec::Real {
                unit: $u,
                rule: $crate::params::Rule::$r,
                range: $crate::__param_range!($($lo, $hi)?),
            },
        }
    };
    (($ty:ty) reals($n:literal, $u:literal, $r:ident, $d:expr, $desc:literal $(, range($lo:expr, $hi:expr))?)) => {
        $crate::params::Meta {
            name: $n,
            description: $desc,
            spec: $crate::params::Spec::Reals {
                unit: $u,
                rule: $crate::params::Rule::$r,
                len: <$ty as $crate::params::RealArray>::LEN,
                range: $crate::__param_range!($($lo, $hi)?),
            },
        }
    };
    (($ty:ty) integer($n:literal, $d:expr, $desc:literal $(, range($lo:expr, $hi:expr))?)) => {
        $crate::params::Meta {
            name: $n,
            description: $desc,
            spec: $crate::params::Spec::Integer { range: $crate::__param_range!($($lo, $hi)?) },
        }
    };
    (($ty:ty) seed($n:literal, $d:expr, $desc:literal)) => {
        $crate::params::Meta { name: $n, description: $desc, spec: $crate::params::Spec::Seed }
    };
    (($ty:ty) boolean($n:literal, $d:expr, $desc:literal)) => {
        $crate::params::Meta { name: $n, description: $desc, spec: $crate::params::Spec::Boolean }
    };
    (($ty:ty) choice($n:literal, $d:expr, $desc:literal)) => {
        $crate::params::Meta {
            name: $n,
            description: $desc,
            spec: $crate::params::Spec::Choice(<$ty as $crate::params::Choice>::TYPE),
        }
    };
    (($ty:ty) group($note:literal)) => {
        $crate::params::Meta {
            name: "",
            description: "",
            spec: $crate::params::Spec::Group {
                note: $note,
                fields: <$ty as $crate::params::Fields>::FIELDS,
            },
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __param_access {
    (real $f:ident) => {
        $crate::params::Access {
            value: |s| $crate::params::Value::Real(s.$f),
            slot: |s| $crate::params::Slot::Real(&mut s.$f),
        }
    };
    (reals $f:ident) => {
        $crate::params::Access {
            value: |s| $crate::params::Value::Reals(&s.$f),
            slot: |s| $crate::params::Slot::Reals(&mut s.$f),
        }
    };
    (integer $f:ident) => {
        $crate::params::Access {
            value: |s| $crate::params::Value::Integer($crate::params::IntegerSlot::get(&s.$f)),
            slot: |s| $crate::params::Slot::Integer(&mut s.$f),
        }
    };
    (seed $f:ident) => {
        $crate::__param_access!(integer $f)
    };
    (boolean $f:ident) => {
        $crate::params::Access {
            value: |s| $crate::params::Value::Boolean(s.$f),
            slot: |s| $crate::params::Slot::Boolean(&mut s.$f),
        }
    };
    (choice $f:ident) => {
        $crate::params::Access {
            value: |s| $crate::params::Value::Choice($crate::params::Choice::index(s.$f)),
            slot: |s| $crate::params::Slot::Choice(&mut s.$f),
        }
    };
    (group $f:ident) => {
        $crate::params::Access {
            value: |s| $crate::params::Value::Group(&s.$f),
            slot: |s| $crate::params::Slot::Group(&mut s.$f),
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __param_ids {
    ([$($n:tt)*]) => {};
    ([$($n:tt)*] $f:ident $($rest:ident)*) => {
        #[doc = concat!("The id of the field `", stringify!($f), "`.")]
        pub const $f: $crate::params::FieldId = $crate::params::FieldId::field(0 $(+ $n)*);
        $crate::__param_ids!([$($n)* 1] $($rest)*);
    };
}
