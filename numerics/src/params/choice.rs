//! Choices: enumerations whose items (name and description) are declared
//! with the Rust enum itself ([`choice!`](crate::choice)), so that a table
//! can show them as an enumeration or as an integer with its items named,
//! whichever a tool handles.

/// The items of a choice type, in declaration order: an item's index is
/// its position.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ChoiceType {
    /// The type's name as tools show it.
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [Item],
}

/// One item of a choice type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Item {
    pub name: &'static str,
    pub description: &'static str,
}

/// An enum declared with [`choice!`](crate::choice).
pub trait Choice: Copy + PartialEq + 'static {
    const TYPE: &'static ChoiceType;
    /// The position of the item in [`Choice::TYPE`].
    fn index(self) -> usize;
    /// The item at `i`, if any.
    fn from_index(i: usize) -> Option<Self>;
    /// The item's name.
    fn name(self) -> &'static str {
        Self::TYPE.items[self.index()].name
    }
}

/// Declares a `Copy` enum (serde included) with its type name and, per
/// item, a name and a description, as a [`Choice`]:
///
/// ```
/// mbs_numerics::choice! {
///     /// How to integrate.
///     pub enum Method as "Method", "The integration method" {
///         /// Explicit Euler.
///         Euler = "euler", "Explicit Euler";
///         /// Classic Runge-Kutta.
///         Rk4 = "rk4", "Classic fourth-order Runge-Kutta";
///     }
/// }
/// use mbs_numerics::params::Choice;
/// assert_eq!((Method::Rk4.index(), Method::Rk4.name()), (1, "rk4"));
/// assert_eq!(Method::from_index(0), Some(Method::Euler));
/// ```
#[macro_export]
macro_rules! choice {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident as $tname:literal, $tdesc:literal {
            $( $(#[$vmeta:meta])* $variant:ident = $iname:literal, $idesc:literal; )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
        $vis enum $name {
            $( $(#[$vmeta])* $variant, )+
        }

        impl $crate::params::Choice for $name {
            const TYPE: &'static $crate::params::ChoiceType = &$crate::params::ChoiceType {
                name: $tname,
                description: $tdesc,
                items: &[ $( $crate::params::Item { name: $iname, description: $idesc }, )+ ],
            };
            fn index(self) -> usize {
                self as usize
            }
            fn from_index(i: usize) -> Option<Self> {
                [ $( Self::$variant, )+ ].get(i).copied()
            }
        }
    };
}
