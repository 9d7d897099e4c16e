//! FMI 2.0 `modelDescription.xml` (standard chapter 2.2): serde types that write and read
//! the file, the GUID derivation, and [`check`], which applies the standard's consistency
//! rules the way an importer does (section 2.2.7 table of causality/variability/initial,
//! start-value rules, section 2.2.8 ModelStructure).

mod rules;
mod types;

pub use rules::{check, default_initial, parse_unit, Problem};
pub use types::*;

/// Serialize a model description to an XML document (UTF-8, two-space indent).
pub fn to_xml(md: &ModelDescription) -> Result<String, quick_xml::SeError> {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    serde::Serialize::serialize(md, ser)?;
    Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
}

/// Parse a model description from XML text, within the default [`ParseLimits`] (a
/// description beyond them is an error naming the limit, found by a streaming pass that
/// allocates nothing per element before the text is deserialized).
pub fn from_xml(xml: &str) -> Result<ModelDescription, quick_xml::DeError> {
    from_xml_limited(xml, &ParseLimits::default())
}

/// Bounds on a `modelDescription.xml` from an untrusted FMU, so that parsing it cannot take
/// unbounded memory or stack. hydroarm's own FMUs: at most 237 kB, 375 variables, depth 4.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParseLimits {
    /// Largest text, bytes (default 16 MiB).
    pub max_bytes: usize,
    /// Most `<ScalarVariable>` elements (default 100,000).
    pub max_variables: usize,
    /// Deepest element nesting (default 64).
    pub max_depth: usize,
}

impl Default for ParseLimits {
    fn default() -> Self {
        ParseLimits { max_bytes: 16 << 20, max_variables: 100_000, max_depth: 64 }
    }
}

/// [`from_xml`] with explicit limits. The text is first read as a stream of XML events
/// (no tree is built): its size, the number of `ScalarVariable` elements and the nesting
/// depth are checked there, and malformed XML stops there too; only then is it deserialized.
pub fn from_xml_limited(xml: &str, limits: &ParseLimits) -> Result<ModelDescription, quick_xml::DeError> {
    use quick_xml::events::Event;
    let fail = |m: String| quick_xml::DeError::Custom(m);
    if xml.len() > limits.max_bytes {
        return Err(fail(format!("modelDescription.xml has {} bytes, more than the limit of {} bytes", xml.len(), limits.max_bytes)));
    }
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut depth, mut variables) = (0usize, 0usize);
    loop {
        let event = reader.read_event().map_err(|e| fail(format!("malformed XML at byte {}: {e}", reader.buffer_position())))?;
        let name_is_variable = |e: &quick_xml::events::BytesStart| e.local_name().into_inner() == "ScalarVariable";
        match event {
            Event::Start(e) => {
                depth += 1;
                if depth > limits.max_depth {
                    return Err(fail(format!("elements nested {depth} deep at byte {}, more than the limit of {}", reader.buffer_position(), limits.max_depth)));
                }
                variables += name_is_variable(&e) as usize;
            }
            Event::Empty(e) => variables += name_is_variable(&e) as usize,
            Event::End(_) => depth = depth.saturating_sub(1),
            Event::Eof => break,
            _ => {}
        }
        if variables > limits.max_variables {
            return Err(fail(format!("more than the limit of {} ScalarVariable elements", limits.max_variables)));
        }
    }
    quick_xml::de::from_str(xml)
}

/// Namespace of hydroarm's interface GUIDs (a fixed random UUID).
const GUID_NAMESPACE: uuid::Uuid = uuid::Uuid::from_u128(0x5d0c_8a0e_43b2_4f5e_9a51_2f7e_6c1d_0b93);

/// The GUID of an interface: a name-based (v5) UUID of the description serialized with an
/// empty `guid`, so it changes whenever any name, value reference, type, start value,
/// unit, causality or structure changes, and only then.
pub fn interface_guid(md: &ModelDescription) -> Result<String, quick_xml::SeError> {
    let mut blank = md.clone();
    blank.guid.clear();
    let xml = to_xml(&blank)?;
    let id = uuid::Uuid::new_v5(&GUID_NAMESPACE, xml.as_bytes());
    Ok(format!("{{{}}}", id.hyphenated()))
}

/// Format a real for an XML attribute so that parsing it gives back the same `f64`.
pub fn real_attr(x: f64) -> String {
    format!("{x:?}")
}
