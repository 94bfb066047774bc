//! Option-like parameters as enums: `choice!` declares an enum whose variants are spelled in
//! TOML as the given strings. An unknown value is a parse error of the experiment file (serde's
//! "unknown variant `x`, expected one of `a`, `b`", which the engine reports with file:line:col).

/// Declares a `Copy` enum deserialized from (and serialized to) the given TOML strings, with
/// `as_str`, `NAMES` (every spelling, in declaration order) and `Display`.
///
/// ```ignore
/// choice! {
///     /// Which operator to diagonalize.
///     pub enum Operator { Full = "full", Normal = "normal" }
/// }
/// ```
#[macro_export]
macro_rules! choice {
    (
        $(#[doc = $doc:expr])*
        pub enum $name:ident {
            $( $(#[doc = $vdoc:expr])* $variant:ident = $spelling:literal ),+ $(,)?
        }
    ) => {
        $(#[doc = $doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
        pub enum $name {
            $( $(#[doc = $vdoc])* #[serde(rename = $spelling)] $variant, )+
        }
        impl $name {
            /// Every TOML spelling, in declaration order.
            pub const NAMES: &'static [&'static str] = &[$($spelling),+];
            /// Every choice, in declaration order.
            pub const ALL: &'static [Self] = &[$($name::$variant),+];
            /// The doc comment of every choice, in declaration order (lines joined).
            pub const DOCS: &'static [&'static str] = &[$(concat!($($vdoc),*)),+];
            /// The TOML spelling.
            pub fn as_str(self) -> &'static str {
                match self {
                    $( $name::$variant => $spelling, )+
                }
            }
        }
        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

#[cfg(test)]
mod tests {
    crate::choice! {
        /// A test choice.
        pub enum Colour { Red = "red", DarkBlue = "dark_blue" }
    }

    #[derive(Debug, serde::Deserialize)]
    struct Holder {
        #[allow(dead_code)]
        colour: Colour,
    }

    /// The TOML spelling round-trips; an unknown value names every choice.
    #[test]
    fn spelling_round_trips_and_unknown_lists_the_choices() {
        let h: Holder = toml::from_str("colour = \"dark_blue\"").unwrap();
        assert_eq!(h.colour, Colour::DarkBlue);
        assert_eq!(Colour::DarkBlue.as_str(), "dark_blue");
        assert_eq!(Colour::NAMES, &["red", "dark_blue"]);
        assert_eq!(Colour::ALL, &[Colour::Red, Colour::DarkBlue]);
        assert_eq!(Colour::DOCS, &["", ""]);
        let err = toml::from_str::<Holder>("colour = \"green\"").unwrap_err().to_string();
        assert!(err.contains("unknown variant `green`, expected `red` or `dark_blue`"), "{err}");
    }
}
