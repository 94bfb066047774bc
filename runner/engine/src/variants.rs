//! Parameter blocks selected by a tag: `variants!` declares a kind's parameters as an enum whose
//! variants each carry their own [`params!`](crate::params) struct, chosen by one TOML key.
//!
//! ```text
//! variants! {
//!     /// Parameters of the `gallery` kind: one block per surface.
//!     pub enum GalleryParams : "surface" = "enneper" {
//!         /// The discrete CMC cylinder of §5.1.
//!         Cylinder = "cylinder" (CylinderParams),
//!         /// Enneper's disk |w| < r.
//!         Enneper = "enneper" (EnneperParams),
//!     }
//! }
//! ```
//!
//! In an experiment file the point stays one flat table (`surface = "cylinder"`, `radius = 1.2`,
//! …): the tag picks the block and the other keys are that block's fields, with its defaults. A
//! key of another block is an error that names the blocks taking it ("unknown field `neck`:
//! surface = "enneper" does not take it; surface = "unduloid" does"), a key of no block is
//! serde's "unknown field" with the block's own fields listed. Several tags may share one block
//! type (figures of one family). The canonical table is the tag plus the block's fields.
//!
//! Keys for one tag only go in a table named by its spelling (`[params."5.9"]`,
//! `keyframe_triangles = 31`): at points of that tag they join the flat table, elsewhere they are
//! dropped (checked against that tag's block all the same), so one file can set a key on the
//! points whose blocks take it without making it a swept column.
//!
//! `polycmc list` shows the tag with its choices, then every field once, prefixed with the tags
//! that take it (unless every block does) and, where the blocks' defaults differ, each block's
//! default.

use crate::kind::ParamDoc;

/// The documentation of a tagged parameter enum: the tag first, then every field of every block
/// once (in first-appearance order), its doc prefixed with the tags that take it unless all do.
pub fn variant_docs(
    tag: &'static str,
    tag_doc: &str,
    default: Option<&'static str>,
    blocks: &[(&'static str, &'static str, Vec<ParamDoc>)],
) -> Vec<ParamDoc> {
    let mut docs = vec![ParamDoc {
        name: tag,
        ty: "string",
        default: default.map(|d| format!("{d:?}")),
        choices: blocks.iter().map(|(spelling, _, _)| spelling.to_string()).collect(),
        doc: tag_doc.to_string(),
    }];
    let mut names: Vec<&'static str> = Vec::new();
    for (_, _, fields) in blocks {
        for f in fields {
            if !names.contains(&f.name) {
                names.push(f.name);
            }
        }
    }
    for name in names {
        let takers: Vec<(&str, &ParamDoc)> = blocks
            .iter()
            .filter_map(|(spelling, _, fields)| fields.iter().find(|f| f.name == name).map(|f| (*spelling, f)))
            .collect();
        let first = takers[0].1;
        let spellings: Vec<&str> = takers.iter().map(|(s, _)| *s).collect();
        let mut doc = match takers.len() == blocks.len() {
            true => first.doc.clone(),
            false => format!("({tag} = {}) {}", spellings.join(" | "), first.doc),
        };
        let default = if takers.iter().all(|(_, f)| f.default == first.default) {
            first.default.clone()
        } else {
            let each: Vec<String> =
                takers.iter().map(|(s, f)| format!("{s}: {}", f.default.as_deref().unwrap_or("required"))).collect();
            doc.push_str(&format!(" Defaults: {}.", each.join(", ")));
            Some("per block".to_string())
        };
        docs.push(ParamDoc { name, ty: first.ty, default, choices: first.choices.clone(), doc });
    }
    docs
}

/// The message for `key`, which the block of `tag = chosen` does not take: the tags whose blocks
/// do, or `None` when no block takes it (serde's own message then lists the block's fields).
pub fn foreign_key_message(
    tag: &str,
    chosen: &str,
    key: &str,
    blocks: &[(&'static str, &'static str, Vec<ParamDoc>)],
) -> Option<String> {
    let takers: Vec<String> = blocks
        .iter()
        .filter(|(_, _, fields)| fields.iter().any(|f| f.name == key))
        .map(|(spelling, _, _)| format!("{tag} = {spelling:?}"))
        .collect();
    if takers.is_empty() {
        return None;
    }
    let verb = if takers.len() == 1 { "takes" } else { "take" };
    Some(format!("unknown field `{key}`: {tag} = {chosen:?} does not take it; {} {verb} it", takers.join(", ")))
}

/// Removes the tag tables of `table` (a key spelled like a tag whose value is a table: keys of
/// that tag's block only) and merges the chosen tag's into it. A key both in the flat table and in
/// the chosen tag's table, or a key of a tag table its block does not take, is an error.
pub fn merge_tag_tables(
    table: &mut toml::Table,
    tag: &str,
    chosen: &str,
    blocks: &[(&'static str, &'static str, Vec<ParamDoc>)],
) -> Result<(), String> {
    for (spelling, _, fields) in blocks {
        let Some(toml::Value::Table(own)) = table.get(*spelling).cloned() else { continue };
        table.remove(*spelling);
        if let Some(key) = own.keys().find(|k| !fields.iter().any(|f| f.name == k.as_str())) {
            let names: Vec<String> = fields.iter().map(|f| format!("`{}`", f.name)).collect();
            return Err(format!(
                "unknown field `{key}` in the table of {tag} = {spelling:?}, expected one of {}",
                names.join(", ")
            ));
        }
        if *spelling != chosen {
            continue;
        }
        for (k, v) in own {
            if table.contains_key(&k) {
                return Err(format!("`{k}` is set both for every point and for {tag} = {spelling:?}"));
            }
            table.insert(k, v);
        }
    }
    Ok(())
}

/// The first backticked word of a serde message ("unknown field `x`, expected …" → `x`).
pub fn backticked(message: &str) -> Option<&str> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(&message[start..start + len])
}

/// Declares a tagged parameter enum (see the [module docs](crate::variants)): `pub enum Name :
/// "tag" [= "default"] { Variant = "spelling" (BlockType), … }`, each `BlockType` a `params!`
/// struct. Generates serde (flat table in, tag + block out), [`Params`](crate::kind::Params) and
/// `tag(&self)`, the variant's spelling.
#[macro_export]
macro_rules! variants {
    (
        $(#[doc = $doc:expr])*
        pub enum $name:ident : $tag:literal $(= $default:literal)? {
            $( $(#[doc = $vdoc:expr])* $variant:ident = $spelling:literal ($block:ty) ),+ $(,)?
        }
    ) => {
        $(#[doc = $doc])*
        #[derive(Debug, Clone, PartialEq)]
        pub enum $name {
            $( $(#[doc = $vdoc])* $variant($block), )+
        }
        impl $name {
            /// The TOML spelling of the chosen block's tag.
            pub fn tag(&self) -> &'static str {
                match self {
                    $( $name::$variant(_) => $spelling, )+
                }
            }
            /// Every block: its tag spelling, doc and parameter docs.
            fn blocks() -> Vec<(&'static str, &'static str, Vec<$crate::kind::ParamDoc>)> {
                vec![$( ($spelling, concat!($($vdoc),*), <$block as $crate::kind::Params>::docs()), )+]
            }
            /// The tag's value in `table` (the default where absent).
            fn tag_of(table: &toml::Table) -> Result<String, String> {
                match table.get($tag) {
                    Some(toml::Value::String(s)) => Ok(s.clone()),
                    Some(other) => Err(format!("invalid type: {}, expected a string", other.type_str())),
                    None => {
                        let default: Option<&'static str> = None $(.or(Some($default)))?;
                        default.map(str::to_string).ok_or_else(|| format!("missing field `{}`", $tag))
                    }
                }
            }
            /// Parses the flat `table` (tag and block fields) into its block.
            fn from_table(mut table: toml::Table) -> Result<Self, String> {
                let chosen = Self::tag_of(&table)?;
                table.remove($tag);
                $crate::variants::merge_tag_tables(&mut table, $tag, &chosen, &Self::blocks())?;
                let value = toml::Value::Table(table);
                let rewrite = |e: toml::de::Error| {
                    let message = e.message().trim().to_string();
                    let foreign = message
                        .starts_with("unknown field")
                        .then(|| $crate::variants::backticked(&message).map(str::to_string))
                        .flatten()
                        .and_then(|key| $crate::variants::foreign_key_message($tag, &chosen, &key, &Self::blocks()));
                    foreign.unwrap_or(message)
                };
                match chosen.as_str() {
                    $( $spelling => value.try_into::<$block>().map($name::$variant).map_err(rewrite), )+
                    other => {
                        let names: Vec<String> = [$($spelling),+].iter().map(|s| format!("`{s}`")).collect();
                        Err(format!("unknown variant `{other}` of `{}`, expected one of {}", $tag, names.join(", ")))
                    }
                }
            }
        }
        impl<'de> serde::Deserialize<'de> for $name {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let table = <toml::Table as serde::Deserialize>::deserialize(d)?;
                Self::from_table(table).map_err(<D::Error as serde::de::Error>::custom)
            }
        }
        impl serde::Serialize for $name {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                let block = match self {
                    $( $name::$variant(p) => toml::Value::try_from(p), )+
                };
                let mut table = match block {
                    Ok(toml::Value::Table(t)) => t,
                    Ok(_) => return Err(<S::Error as serde::ser::Error>::custom("a parameter block is not a table")),
                    Err(e) => return Err(<S::Error as serde::ser::Error>::custom(e)),
                };
                table.insert($tag.into(), toml::Value::String(self.tag().into()));
                serde::Serialize::serialize(&table, s)
            }
        }
        impl $crate::kind::Params for $name {
            fn docs() -> Vec<$crate::kind::ParamDoc> {
                let default: Option<&'static str> = None $(.or(Some($default)))?;
                $crate::variants::variant_docs($tag, concat!($($doc),*).trim(), default, &Self::blocks())
            }
            fn key_of_type_error(table: &toml::Table) -> Option<String> {
                let Ok(chosen) = Self::tag_of(table) else { return Some($tag.to_string()) };
                let mut rest = table.clone();
                rest.remove($tag);
                if $crate::variants::merge_tag_tables(&mut rest, $tag, &chosen, &Self::blocks()).is_err() {
                    return None;
                }
                match chosen.as_str() {
                    $( $spelling => <$block as $crate::kind::Params>::key_of_type_error(&rest), )+
                    _ => Some($tag.to_string()),
                }
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use crate::kind::Params;

    crate::params! {
        /// A round block.
        pub struct Round {
            /// Radius.
            radius: f64 = 1.0,
            /// Rings.
            rings: usize = 8,
        }
    }
    crate::params! {
        /// A waisted block.
        pub struct Waisted {
            /// Radius.
            radius: f64 = 2.0,
            /// Neck radius.
            neck: f64 = 0.5,
        }
    }
    crate::variants! {
        /// Which shape.
        pub enum Shape : "shape" = "round" {
            /// Round.
            Disc = "disc" (Round),
            /// Also round.
            Ball = "round" (Round),
            /// Waisted.
            Waist = "waist" (Waisted),
        }
    }

    fn parse(text: &str) -> Result<Shape, String> {
        toml::from_str::<Shape>(text).map_err(|e| e.message().to_string())
    }

    #[test]
    fn the_tag_selects_the_block_with_its_defaults() {
        assert_eq!(parse("shape = \"waist\"").unwrap(), Shape::Waist(Waisted { radius: 2.0, neck: 0.5 }));
        assert_eq!(parse("rings = 4").unwrap(), Shape::Ball(Round { radius: 1.0, rings: 4 }));
        assert_eq!(parse("shape = \"disc\"").unwrap().tag(), "disc");
    }

    #[test]
    fn a_key_of_another_block_names_the_blocks_that_take_it() {
        let e = parse("shape = \"disc\"\nneck = 0.3").unwrap_err();
        assert_eq!(e, "unknown field `neck`: shape = \"disc\" does not take it; shape = \"waist\" takes it");
        let e = parse("shape = \"waist\"\nrings = 3").unwrap_err();
        assert!(e.contains("shape = \"disc\", shape = \"round\" take it"), "{e}");
        let e = parse("shape = \"waist\"\nbogus = 3").unwrap_err();
        assert!(e.starts_with("unknown field `bogus`, expected"), "{e}");
        let e = parse("shape = \"cube\"").unwrap_err();
        assert!(e.contains("unknown variant `cube`") && e.contains("`waist`"), "{e}");
    }

    #[test]
    fn a_tag_table_sets_keys_of_that_tag_only() {
        let tables = "[waist]\nneck = 0.25\n[disc]\nrings = 3\n";
        assert_eq!(
            parse(&format!("shape = \"waist\"\n{tables}")).unwrap(),
            Shape::Waist(Waisted { radius: 2.0, neck: 0.25 })
        );
        assert_eq!(
            parse(&format!("shape = \"round\"\n{tables}")).unwrap(),
            Shape::Ball(Round { radius: 1.0, rings: 8 })
        );
        let e = parse("shape = \"round\"\n[waist]\nrings = 3").unwrap_err();
        assert!(
            e.starts_with("unknown field `rings` in the table of shape = \"waist\", expected one of `radius`"),
            "{e}"
        );
        let e = parse("shape = \"waist\"\nneck = 0.1\n[waist]\nneck = 0.2").unwrap_err();
        assert_eq!(e, "`neck` is set both for every point and for shape = \"waist\"");
        let t = toml::Value::try_from(parse(&format!("shape = \"disc\"\n{tables}")).unwrap()).unwrap();
        assert_eq!(t.as_table().unwrap().len(), 3, "canonical: the tag and the block, no tag tables");
    }

    #[test]
    fn the_canonical_table_is_the_tag_and_the_block() {
        let t = toml::Value::try_from(parse("shape = \"waist\"\nneck = 0.25").unwrap()).unwrap();
        let t = t.as_table().unwrap();
        assert_eq!(t.len(), 3);
        assert_eq!(t["shape"].as_str(), Some("waist"));
        assert_eq!(t["neck"].as_float(), Some(0.25));
        let back: Shape = toml::Value::Table(t.clone()).try_into().unwrap();
        assert_eq!(back, Shape::Waist(Waisted { radius: 2.0, neck: 0.25 }));
    }

    #[test]
    fn docs_list_the_tag_then_each_field_once() {
        let docs = Shape::docs();
        let names: Vec<&str> = docs.iter().map(|d| d.name).collect();
        assert_eq!(names, ["shape", "radius", "rings", "neck"]);
        assert_eq!(docs[0].choices, ["disc", "round", "waist"]);
        assert_eq!(docs[0].default.as_deref(), Some("\"round\""));
        assert!(docs[1].doc.starts_with("Radius."), "every block takes it: {}", docs[1].doc);
        assert!(docs[2].doc.starts_with("(shape = disc | round) Rings."), "{}", docs[2].doc);
        assert_eq!(docs[1].default.as_deref(), Some("per block"));
        assert!(docs[1].doc.contains("disc: 1.0, round: 1.0, waist: 2.0"), "{}", docs[1].doc);
        assert_eq!(docs[3].default.as_deref(), Some("0.5"));
        let mut bad = toml::Table::new();
        bad.insert("shape".into(), toml::Value::String("waist".into()));
        bad.insert("neck".into(), toml::Value::String("thin".into()));
        assert_eq!(Shape::key_of_type_error(&bad).as_deref(), Some("neck"));
    }
}
