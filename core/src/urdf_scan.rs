//! The URDF's text checked before urdf-rs parses it: nesting depth (urdf-rs and every XML
//! parser recurse per level), the structure of each `<joint>` and `<link>` and every number
//! attribute, each error naming the element and attribute (urdf-rs's own messages name
//! neither), and the limits whose `lower` / `upper` are absent (urdf-rs reads them as 0).

use roxmltree::Node;

/// Deepest element nesting a URDF may have: a real one nests about five deep, and the URDF
/// parser recurses per level (tens of thousands would overflow the stack).
pub const MAX_URDF_DEPTH: usize = 64;

/// How deep an SRDF, a COLLADA mesh or a `package.xml` may nest (a COLLADA node tree nests
/// deeper than a URDF; thousands of levels overflow the XML readers' stacks).
pub const MAX_XML_DEPTH: usize = 256;

/// `text` checked to nest at most [`MAX_XML_DEPTH`] levels, before any XML parser reads it.
pub(crate) fn check_depth(text: &str) -> Result<(), String> {
    match too_deep(text, MAX_XML_DEPTH) {
        Some(at) => Err(format!("elements nest deeper than {MAX_XML_DEPTH} at byte {at}")),
        None => Ok(()),
    }
}

/// The largest coordinate a joint or shape origin may have, m: a robot spans a few metres, and
/// poses composed from origins near `f64::MAX` overflow.
pub const MAX_ORIGIN_COORDINATE: f64 = 1e6;

/// URDF's joint types.
const JOINT_TYPES: [&str; 7] = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar", "spherical"];

/// Number attributes of the elements inside a joint or link: `(element, attribute, count)`.
const NUMBER_ATTRIBUTES: [(&str, &str, usize); 30] = [
    ("origin", "xyz", 3),
    ("origin", "rpy", 3),
    ("axis", "xyz", 3),
    ("limit", "lower", 1),
    ("limit", "upper", 1),
    ("limit", "effort", 1),
    ("limit", "velocity", 1),
    ("mimic", "multiplier", 1),
    ("mimic", "offset", 1),
    ("dynamics", "damping", 1),
    ("dynamics", "friction", 1),
    ("safety_controller", "soft_lower_limit", 1),
    ("safety_controller", "soft_upper_limit", 1),
    ("safety_controller", "k_position", 1),
    ("safety_controller", "k_velocity", 1),
    ("box", "size", 3),
    ("cylinder", "radius", 1),
    ("cylinder", "length", 1),
    ("capsule", "radius", 1),
    ("capsule", "length", 1),
    ("sphere", "radius", 1),
    ("mesh", "scale", 3),
    ("color", "rgba", 4),
    ("mass", "value", 1),
    ("inertia", "ixx", 1),
    ("inertia", "iyy", 1),
    ("inertia", "izz", 1),
    ("inertia", "ixy", 1),
    ("inertia", "ixz", 1),
    ("inertia", "iyz", 1),
];

/// What the URDF's text says that urdf-rs's parse loses.
pub(crate) struct UrdfScan {
    /// The joints whose `<limit>` (or a revolute or prismatic joint's missing `<limit>`) leaves
    /// out `lower` or `upper`: `(joint, lower, upper)`, true where absent.
    pub missing_limits: Vec<(String, bool, bool)>,
    /// The links that have an `<inertial>` element (urdf-rs reads an absent one as zeros).
    pub links_with_inertial: std::collections::HashSet<String>,
}

/// Checks the URDF's XML before it is parsed (well-formed, at most [`MAX_URDF_DEPTH`] deep, each
/// joint and link well-formed) and reads what urdf-rs's parse loses ([`UrdfScan`]).
pub(crate) fn scan_urdf(text: &str) -> Result<UrdfScan, String> {
    // Before any XML parser: they recurse per level too.
    if let Some(at) = too_deep(text, MAX_URDF_DEPTH) {
        return Err(format!(
            "elements nest deeper than {MAX_URDF_DEPTH} at byte {at}; a URDF nests at most {MAX_URDF_DEPTH}"
        ));
    }
    let doc = roxmltree::Document::parse(text).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    if !root.has_tag_name("robot") {
        return Err(format!("the root element is <{}>; a URDF's is <robot>", root.tag_name().name()));
    }
    let mut missing = Vec::new();
    let mut links_with_inertial = std::collections::HashSet::new();
    // Only the robot's own children: <transmission> and <gazebo> hold <joint> elements too.
    for node in root.children().filter(|n| n.is_element()) {
        let kind = node.tag_name().name();
        if kind != "joint" && kind != "link" {
            continue;
        }
        let Some(name) = node.attribute("name") else {
            return Err(format!("a <{kind}> (line {}) has no name attribute", line_of(&node)));
        };
        let owner = format!("{kind} '{name}'");
        if kind == "link" && node.children().any(|c| c.has_tag_name("inertial")) {
            links_with_inertial.insert(name.to_string());
        }
        if kind == "joint" {
            check_joint(&node, &owner)?;
            match node.children().find(|c| c.has_tag_name("limit")) {
                Some(limit) => {
                    let (lower, upper) = (limit.attribute("lower").is_none(), limit.attribute("upper").is_none());
                    if lower || upper {
                        missing.push((name.to_string(), lower, upper));
                    }
                }
                // A revolute or prismatic joint with no `<limit>` at all (urdf-rs: [0, 0]).
                None if matches!(node.attribute("type"), Some("revolute" | "prismatic")) => {
                    missing.push((name.to_string(), true, true));
                }
                None => {}
            }
        }
        for element in node.descendants().filter(|n| n.is_element()) {
            check_numbers(&element, &owner)?;
        }
    }
    Ok(UrdfScan { missing_limits: missing, links_with_inertial })
}

fn line_of(node: &Node) -> u32 {
    node.document().text_pos_at(node.range().start).row
}

/// A joint has a known type and a parent and a child link.
fn check_joint(joint: &Node, owner: &str) -> Result<(), String> {
    let Some(kind) = joint.attribute("type") else {
        return Err(format!("{owner}: no type attribute (one of {})", JOINT_TYPES.join(", ")));
    };
    if !JOINT_TYPES.contains(&kind) {
        return Err(format!("{owner}: type '{kind}' is not a URDF joint type (one of {})", JOINT_TYPES.join(", ")));
    }
    for end in ["parent", "child"] {
        match joint.children().find(|c| c.has_tag_name(end)) {
            None => return Err(format!("{owner}: no <{end} link=\"...\"/>")),
            Some(element) if element.attribute("link").is_none() => {
                return Err(format!("{owner}: <{end}> has no link attribute"));
            }
            Some(_) => {}
        }
    }
    Ok(())
}

/// The element's number attributes hold the right count of numbers; origins stay within
/// [`MAX_ORIGIN_COORDINATE`].
fn check_numbers(element: &Node, owner: &str) -> Result<(), String> {
    let tag = element.tag_name().name();
    for &(_, attribute, count) in NUMBER_ATTRIBUTES.iter().filter(|(t, ..)| *t == tag) {
        let Some(text) = element.attribute(attribute) else { continue };
        let numbers: Result<Vec<f64>, _> = text.split_whitespace().map(str::parse::<f64>).collect();
        let what = |expected: String| format!("{owner}: <{tag} {attribute}=\"{text}\">: expected {expected}");
        match numbers {
            Err(_) => return Err(what(format!("{count} number{}", if count == 1 { "" } else { "s" }))),
            Ok(values) if values.len() != count => return Err(what(format!("{count} numbers, got {}", values.len()))),
            Ok(values) if tag == "origin" && attribute == "xyz" => {
                if !values.iter().all(|v| v.abs() <= MAX_ORIGIN_COORDINATE) {
                    return Err(what(format!("finite coordinates of at most {MAX_ORIGIN_COORDINATE:e} m")));
                }
            }
            Ok(_) => {}
        }
    }
    Ok(())
}

/// The byte at which element nesting first exceeds `limit`, by a linear scan of the tags
/// (comments, declarations, processing instructions and quoted attribute values skipped);
/// malformed XML is left for the parser to report.
pub(crate) fn too_deep(text: &str, limit: usize) -> Option<usize> {
    let bytes = text.as_bytes();
    let (mut depth, mut i) = (0usize, 0usize);
    let skip_past = |from: usize, end: &str| text[from..].find(end).map_or(bytes.len(), |k| from + k + end.len());
    while let Some(k) = text[i..].find('<') {
        let at = i + k;
        let rest = &text[at..];
        if rest.starts_with("<!--") {
            i = skip_past(at, "-->");
        } else if rest.starts_with("<![CDATA[") {
            i = skip_past(at, "]]>");
        } else if rest.starts_with("<?") {
            i = skip_past(at, "?>");
        } else if rest.starts_with("<!") || rest.starts_with("</") {
            depth = depth.saturating_sub(usize::from(rest.starts_with("</")));
            i = skip_past(at, ">");
        } else {
            // An opening tag: find its end outside quotes; `/>` closes it at once.
            let mut j = at + 1;
            let mut quote = None;
            while j < bytes.len() {
                match (quote, bytes[j]) {
                    (None, b'"' | b'\'') => quote = Some(bytes[j]),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    _ => {}
                }
                j += 1;
            }
            if bytes.get(j.wrapping_sub(1)) != Some(&b'/') {
                depth += 1;
                if depth > limit {
                    return Some(at);
                }
            }
            i = j + 1;
        }
        if i >= bytes.len() {
            break;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nesting_is_counted_through_comments_quotes_and_empty_elements() {
        let text = r#"<?xml version="1.0"?><!-- <a><a><a> --><r a="x>y/"><b/><c><d>t</d></c><![CDATA[<e><e>]]></r>"#;
        assert_eq!(too_deep(text, 3), None);
        assert_eq!(too_deep(text, 2), Some(text.find("<d>").unwrap()));
        assert_eq!(too_deep("<a><b><c/></b></a>", 2), None);
    }
}
