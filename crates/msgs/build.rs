//! Reads the interface definitions in `interfaces/<package>/{msg,srv}/` and writes
//! `$OUT_DIR/interfaces.rs`: for every message, service request/response/event and
//! service, its full type name, its RIHS01 type hash and its rosbag2 `ros2msg` schema text.
//!
//! The hash follows REP-2011 as implemented by ROS's `rosidl_generator_type_description`
//! (`rosidl_generator_type_description/__init__.py`, read through PyPI `rosbags`'
//! `Typestore.hash_rihs01`, which hashes the same JSON):
//! - a type description is `{"type_description": T, "referenced_type_descriptions": [R...]}`,
//!   `T = {"type_name": "pkg/msg/Name", "fields": [F...]}`, each field
//!   `{"name", "type": {"type_id", "capacity", "string_capacity", "nested_type_name"}}`;
//!   the referenced types are every nested type reached from T (transitively, T itself
//!   excluded), sorted by type name; constants, default values and comments are not part
//!   of it;
//! - `type_id` is the `type_description_interfaces/msg/FieldType` constant: nested 1, int8 2,
//!   uint8 3, int16 4, uint16 5, int32 6, uint32 7, int64 8, uint64 9, float32 10,
//!   float64 11, char 13, bool 15, byte (octet) 16, string 17, wstring 18, bounded string 21,
//!   bounded wstring 22; plus 48 for a fixed array, 96 for a bounded sequence, 144 for an
//!   unbounded sequence; `capacity` is the array size or sequence bound;
//! - a `.msg` `char` is IDL `uint8` (rosidl_adapter's msg-to-IDL mapping), so it hashes as
//!   uint8 (3): `service_msgs/msg/ServiceEventInfo`'s published hash needs that, and PyPI
//!   `rosbags` 0.11 hashes it as char (13) instead;
//! - a structure without fields gets one `uint8 structure_needs_at_least_one_member`;
//! - a service `pkg/srv/S` is the struct with fields `request_message` (`S_Request`),
//!   `response_message` (`S_Response`) and `event_message` (`S_Event`), where `S_Event` is
//!   `service_msgs/ServiceEventInfo info`, `S_Request[<=1] request`,
//!   `S_Response[<=1] response`;
//! - the JSON text is Python's `json.dumps` with its default separators (`", "`, `": "`),
//!   keys in the order above; the hash is `RIHS01_` + lowercase hex SHA-256 of it.
//!
//! The schema text is the one rosbag2 writes (`ros2msg`): the type's own definition, then
//! for each nested type reached (depth first, first appearance) a line of 80 `=`, a line
//! `MSG: pkg/Name` and that type's definition.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;

use sha2::{Digest, Sha256};

/// One field of a structure, as the hash sees it.
#[derive(Clone)]
struct Field {
    name: String,
    type_id: u32,
    capacity: u64,
    string_capacity: u64,
    nested: String,
}

/// A structure: its full name, fields and the `.msg` text it was parsed from.
struct Struct {
    fields: Vec<Field>,
    text: String,
}

fn primitive_id(name: &str) -> Option<u32> {
    Some(match name {
        "int8" => 2,
        "uint8" | "char" => 3,
        "int16" => 4,
        "uint16" => 5,
        "int32" => 6,
        "uint32" => 7,
        "int64" => 8,
        "uint64" => 9,
        "float32" => 10,
        "float64" => 11,
        "bool" => 15,
        "byte" => 16,
        "string" => 17,
        "wstring" => 18,
        _ => return None,
    })
}

/// Parses one field type (`float64[9]`, `string<=8`, `geometry_msgs/Pose[]`) of package `pkg`.
fn parse_type(pkg: &str, spec: &str, ctx: &str) -> Field {
    let (elem, increment, capacity) = match spec.find('[') {
        None => (spec, 0, 0),
        Some(i) => {
            let inner = spec[i + 1..]
                .strip_suffix(']')
                .unwrap_or_else(|| panic!("{ctx}: bad array type {spec:?}"));
            let elem = &spec[..i];
            if inner.is_empty() {
                (elem, 144, 0)
            } else if let Some(bound) = inner.strip_prefix("<=") {
                (
                    elem,
                    96,
                    bound
                        .parse()
                        .unwrap_or_else(|_| panic!("{ctx}: bad bound {spec:?}")),
                )
            } else {
                (
                    elem,
                    48,
                    inner
                        .parse()
                        .unwrap_or_else(|_| panic!("{ctx}: bad size {spec:?}")),
                )
            }
        }
    };
    let (base, string_capacity) = match elem.split_once("<=") {
        Some((b, n)) => (
            b,
            n.parse()
                .unwrap_or_else(|_| panic!("{ctx}: bad string bound {spec:?}")),
        ),
        None => (elem, 0),
    };
    let (type_id, nested) = if let Some(id) = primitive_id(base) {
        match (id, string_capacity) {
            (17, n) if n > 0 => (21, String::new()),
            (18, n) if n > 0 => (22, String::new()),
            _ => (id, String::new()),
        }
    } else {
        let full = match base.split_once('/') {
            Some((p, n)) => format!("{p}/msg/{n}"),
            None => format!("{pkg}/msg/{base}"),
        };
        (1, full)
    };
    Field {
        name: String::new(),
        type_id: type_id + increment,
        capacity,
        string_capacity,
        nested,
    }
}

/// Parses `.msg` text (one side of a `.srv`) of package `pkg` into its fields.
fn parse_msg(pkg: &str, text: &str, ctx: &str) -> Vec<Field> {
    let mut fields = Vec::new();
    for (n, raw) in text.lines().enumerate() {
        let ctx = format!("{ctx}:{}", n + 1);
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let (spec, rest) = line
            .split_once(char::is_whitespace)
            .unwrap_or_else(|| panic!("{ctx}: expected `type name`, got {line:?}"));
        let rest = rest.trim_start();
        let name_end = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        let after = rest[name_end..].trim_start();
        if after.starts_with('=') {
            continue; // a constant: not part of the layout nor of the hash
        }
        let mut field = parse_type(pkg, spec, &ctx);
        field.name = rest[..name_end].to_string();
        assert!(!field.name.is_empty(), "{ctx}: field without a name");
        fields.push(field);
    }
    if fields.is_empty() {
        fields.push(Field {
            name: "structure_needs_at_least_one_member".into(),
            type_id: 3,
            capacity: 0,
            string_capacity: 0,
            nested: String::new(),
        });
    }
    fields
}

fn nested(name: &str, type_id: u32, capacity: u64) -> Field {
    Field {
        name: name.into(),
        type_id,
        capacity,
        string_capacity: 0,
        nested: String::new(),
    }
}

/// Reads every package under `root` into `structs`; returns the service names.
fn read_interfaces(root: &Path, structs: &mut BTreeMap<String, Struct>) -> Vec<String> {
    let mut services = Vec::new();
    let mut packages: Vec<_> = std::fs::read_dir(root)
        .expect("interfaces/")
        .flatten()
        .collect();
    packages.sort_by_key(|e| e.file_name());
    for pkg_dir in packages.iter().filter(|e| e.path().is_dir()) {
        let pkg = pkg_dir.file_name().to_string_lossy().to_string();
        for kind in ["msg", "srv"] {
            let Ok(dir) = std::fs::read_dir(pkg_dir.path().join(kind)) else {
                continue;
            };
            let mut files: Vec<_> = dir.flatten().map(|e| e.path()).collect();
            files.sort();
            for path in files {
                let stem = path.file_stem().unwrap().to_string_lossy().to_string();
                let text =
                    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
                let ctx = path.display().to_string();
                if kind == "msg" {
                    let fields = parse_msg(&pkg, &text, &ctx);
                    structs.insert(format!("{pkg}/msg/{stem}"), Struct { fields, text });
                    continue;
                }
                let (req, resp) = split_srv(&text, &ctx);
                let base = format!("{pkg}/srv/{stem}");
                for (suffix, part) in [("_Request", req), ("_Response", resp)] {
                    let fields = parse_msg(&pkg, &part, &ctx);
                    structs.insert(format!("{base}{suffix}"), Struct { fields, text: part });
                }
                let mut info = nested("info", 1, 0);
                info.nested = "service_msgs/msg/ServiceEventInfo".into();
                let mut request = nested("request", 97, 1);
                request.nested = format!("{base}_Request");
                let mut response = nested("response", 97, 1);
                response.nested = format!("{base}_Response");
                let event = Struct {
                    fields: vec![info, request, response],
                    text: String::new(),
                };
                structs.insert(format!("{base}_Event"), event);
                let mut fields = Vec::new();
                for (name, suffix) in [
                    ("request_message", "_Request"),
                    ("response_message", "_Response"),
                    ("event_message", "_Event"),
                ] {
                    let mut f = nested(name, 1, 0);
                    f.nested = format!("{base}{suffix}");
                    fields.push(f);
                }
                structs.insert(base.clone(), Struct { fields, text });
                services.push(base);
            }
        }
    }
    services
}

/// The request and response halves of a `.srv` (split at the line `---`).
fn split_srv(text: &str, ctx: &str) -> (String, String) {
    let mut parts = vec![String::new()];
    for line in text.lines() {
        if line.trim() == "---" {
            parts.push(String::new());
        } else {
            let last = parts.last_mut().unwrap();
            last.push_str(line);
            last.push('\n');
        }
    }
    assert!(
        parts.len() == 2,
        "{ctx}: a .srv needs exactly one `---` line"
    );
    let resp = parts.pop().unwrap();
    (parts.pop().unwrap(), resp)
}

fn json_struct(name: &str, s: &Struct, out: &mut String) {
    write!(out, "{{\"type_name\": \"{name}\", \"fields\": [").unwrap();
    for (i, f) in s.fields.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        write!(
            out,
            "{{\"name\": \"{}\", \"type\": {{\"type_id\": {}, \"capacity\": {}, \"string_capacity\": {}, \"nested_type_name\": \"{}\"}}}}",
            f.name, f.type_id, f.capacity, f.string_capacity, f.nested
        )
        .unwrap();
    }
    out.push_str("]}");
}

fn collect_refs(
    name: &str,
    structs: &BTreeMap<String, Struct>,
    seen: &mut BTreeSet<String>,
    order: &mut Vec<String>,
) {
    let s = structs
        .get(name)
        .unwrap_or_else(|| panic!("type {name} is used but has no definition in interfaces/"));
    for f in &s.fields {
        if !f.nested.is_empty() && seen.insert(f.nested.clone()) {
            order.push(f.nested.clone());
            collect_refs(&f.nested, structs, seen, order);
        }
    }
}

fn rihs01(name: &str, structs: &BTreeMap<String, Struct>) -> String {
    let mut seen = BTreeSet::new();
    let mut order = Vec::new();
    collect_refs(name, structs, &mut seen, &mut order);
    seen.remove(name);
    let mut json = String::from("{\"type_description\": ");
    json_struct(name, &structs[name], &mut json);
    json.push_str(", \"referenced_type_descriptions\": [");
    for (i, r) in seen.iter().enumerate() {
        if i > 0 {
            json.push_str(", ");
        }
        json_struct(r, &structs[r], &mut json);
    }
    json.push_str("]}");
    let digest = Sha256::digest(json.as_bytes());
    let mut hex = String::from("RIHS01_");
    for b in digest {
        write!(hex, "{b:02x}").unwrap();
    }
    hex
}

/// The rosbag2 `ros2msg` schema text of a message type.
fn schema_text(name: &str, structs: &BTreeMap<String, Struct>) -> String {
    let mut seen = BTreeSet::new();
    let mut order = Vec::new();
    collect_refs(name, structs, &mut seen, &mut order);
    let mut text = structs[name].text.clone();
    for r in order {
        if !text.ends_with('\n') {
            text.push('\n');
        }
        let short = r.replacen("/msg/", "/", 1);
        write!(
            text,
            "{}\nMSG: {short}\n{}",
            "=".repeat(80),
            structs[&r].text
        )
        .unwrap();
    }
    text
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("interfaces");
    println!("cargo:rerun-if-changed={}", root.display());
    let mut structs = BTreeMap::new();
    let services = read_interfaces(&root, &mut structs);
    let mut out = String::from(
        "/// Every interface type under `interfaces/`, sorted by name (generated by build.rs).\npub(crate) static TYPES: &[TypeInfo] = &[\n",
    );
    for name in structs.keys() {
        let hash = rihs01(name, &structs);
        let is_service = services.contains(name);
        let schema = if is_service || name.ends_with("_Event") {
            String::new()
        } else {
            schema_text(name, &structs)
        };
        writeln!(out, "    TypeInfo {{ name: {name:?}, rihs01: {hash:?}, schema: {schema:?}, is_service: {is_service} }},").unwrap();
    }
    out.push_str("];\n");
    let dest = Path::new(&std::env::var("OUT_DIR").unwrap()).join("interfaces.rs");
    std::fs::write(dest, out).expect("writing interfaces.rs");
}
