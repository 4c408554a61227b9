// Rust types come from the C header, so the header stays the one definition of the wire:
// bindgen makes the structs, and the C preprocessor expands the message table
// SLM_MESSAGES, from which the Kind and Message enums are written here.
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One line of SLM_MESSAGES: kind, NAME, record type, NONE/ONE/MANY.
struct Row {
    kind: i32,
    name: String,
    record: String,
    arity: String,
}

fn main() {
    let inc = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("include");
    let header = inc.join("slm_couple.h");
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    println!("cargo:rerun-if-changed={}", header.display());

    let bindings = bindgen::Builder::default()
        .header(header.to_string_lossy())
        .allowlist_type("slm_.*")
        .allowlist_var("SLM_.*")
        // the kinds come from the table below, typed
        .blocklist_type("slm_msg_kind")
        .blocklist_type("slm_none")
        .derive_default(true)
        .derive_debug(true)
        .derive_partialeq(true)
        .layout_tests(true)
        .generate()
        .expect("bindgen could not read ffi/include/slm_couple.h");
    bindings.write_to_file(out.join("slm_couple.rs")).expect("write bindings");

    let rows = table(&inc, &out);
    std::fs::write(out.join("messages.rs"), messages(&rows)).expect("write messages.rs");
}

/// The rows of SLM_MESSAGES, as the C preprocessor expands them.
fn table(inc: &Path, out: &Path) -> Vec<Row> {
    let src = out.join("slm_messages_table.c");
    std::fs::write(
        &src,
        "#include \"slm_couple.h\"\n\
         #define SLM_ROW_(kind, name, record, records) @ROW kind name record records @END\n\
         SLM_MESSAGES(SLM_ROW_)\n",
    )
    .unwrap();
    let expanded = cc::Build::new().include(inc).file(&src).cargo_metadata(false).expand();
    let text = String::from_utf8_lossy(&expanded);
    let mut rows = Vec::new();
    for chunk in text.split("@ROW").skip(1) {
        let body = chunk.split("@END").next().unwrap_or("");
        let f: Vec<&str> = body.split_whitespace().collect();
        assert_eq!(f.len(), 4, "SLM_MESSAGES row with {} fields: {body}", f.len());
        rows.push(Row {
            kind: f[0].parse().unwrap_or_else(|_| panic!("SLM_MESSAGES: kind '{}' is not a number", f[0])),
            name: f[1].to_string(),
            record: f[2].to_string(),
            arity: f[3].to_string(),
        });
    }
    assert!(!rows.is_empty(), "no rows in SLM_MESSAGES");
    for (i, r) in rows.iter().enumerate() {
        assert!(matches!(r.arity.as_str(), "NONE" | "ONE" | "MANY"), "{}: records must be NONE, ONE or MANY", r.name);
        assert!(r.arity != "NONE" || r.record == "slm_none", "{}: a kind without payload has record slm_none", r.name);
        assert!(r.record != "char" || r.arity == "MANY", "{}: char payloads are texts (MANY)", r.name);
        for s in &rows[..i] {
            assert!(s.kind != r.kind && s.name != r.name, "SLM_MESSAGES: {} and {} clash", s.name, r.name);
        }
    }
    rows
}

fn camel(name: &str) -> String {
    name.split('_')
        .map(|w| {
            let mut c = w.chars();
            c.next().map(|f| f.to_ascii_uppercase().to_string() + &c.as_str().to_ascii_lowercase()).unwrap_or_default()
        })
        .collect()
}

/// The Rust payload type of a row ("" for none).
fn payload(r: &Row) -> String {
    match (r.arity.as_str(), r.record.as_str()) {
        ("NONE", _) => String::new(),
        ("MANY", "char") => "String".into(),
        ("ONE", t) => format!("wire::{t}"),
        (_, t) => format!("Vec<wire::{t}>"),
    }
}

fn messages(rows: &[Row]) -> String {
    let mut s = String::from("// Made by ffi/build.rs from SLM_MESSAGES in ffi/include/slm_couple.h: do not edit.\n\n");
    for r in rows {
        writeln!(s, "pub const SLM_MSG_{}: i32 = {};", r.name, r.kind).unwrap();
    }
    s += "\n/// A message kind (slm_msg_header.kind), one per row of SLM_MESSAGES.\n";
    s += "#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]\n#[repr(i32)]\npub enum Kind {\n";
    for r in rows {
        writeln!(s, "    {} = {},", camel(&r.name), r.kind).unwrap();
    }
    s += "}\n\nimpl Kind {\n    /// Every kind, in table order.\n    pub const ALL: &'static [Kind] = &[";
    s += &rows.iter().map(|r| format!("Kind::{}", camel(&r.name))).collect::<Vec<_>>().join(", ");
    s += "];\n\n    /// The kind with this number, if the table has it.\n    pub fn from_wire(kind: i32) -> Option<Kind> {\n        match kind {\n";
    for r in rows {
        writeln!(s, "            {} => Some(Kind::{}),", r.kind, camel(&r.name)).unwrap();
    }
    s += "            _ => None,\n        }\n    }\n\n    /// The name in the table (\"HELLO\").\n    pub fn name(self) -> &'static str {\n        match self {\n";
    for r in rows {
        writeln!(s, "            Kind::{} => \"{}\",", camel(&r.name), r.name).unwrap();
    }
    s += "        }\n    }\n\n    /// How many records the kind carries.\n    pub fn arity(self) -> Arity {\n        match self {\n";
    for r in rows {
        let a = match r.arity.as_str() {
            "NONE" => "None",
            "ONE" => "One",
            _ => "Many",
        };
        writeln!(s, "            Kind::{} => Arity::{a},", camel(&r.name)).unwrap();
    }
    s += "        }\n    }\n\n    /// Bytes of one payload record (0 without payload).\n    pub fn record_size(self) -> usize {\n        match self {\n";
    for r in rows {
        let size = match (r.arity.as_str(), r.record.as_str()) {
            ("NONE", _) => "0".to_string(),
            (_, "char") => "1".to_string(),
            (_, t) => format!("std::mem::size_of::<wire::{t}>()"),
        };
        writeln!(s, "            Kind::{} => {size},", camel(&r.name)).unwrap();
    }
    s += "        }\n    }\n}\n\n";

    s += "/// A message with its typed payload, one variant per row of SLM_MESSAGES.\n";
    s += "#[derive(Clone, Debug, PartialEq)]\npub enum Message {\n";
    for r in rows {
        let p = payload(r);
        if p.is_empty() {
            writeln!(s, "    {},", camel(&r.name)).unwrap();
        } else {
            writeln!(s, "    {}({p}),", camel(&r.name)).unwrap();
        }
    }
    s += "}\n\nimpl Message {\n    pub fn kind(&self) -> Kind {\n        match self {\n";
    for r in rows {
        let pat = if payload(r).is_empty() { String::new() } else { "(..)".into() };
        writeln!(s, "            Message::{}{pat} => Kind::{},", camel(&r.name), camel(&r.name)).unwrap();
    }
    s += "        }\n    }\n\n    pub fn name(&self) -> &'static str {\n        self.kind().name()\n    }\n";
    for r in rows {
        let p = payload(r);
        if p.is_empty() {
            continue;
        }
        writeln!(
            s,
            "\n    /// The payload of a {n}, or the message back if it is another kind.\n    pub fn into_{l}(self) -> Result<{p}, Message> {{\n        match self {{\n            Message::{c}(p) => Ok(p),\n            m => Err(m),\n        }}\n    }}",
            n = r.name,
            l = r.name.to_ascii_lowercase(),
            c = camel(&r.name)
        )
        .unwrap();
    }
    // Encoding: (count, bytes); decoding from them. Only the channel calls these.
    s += "\n    /// The header count and the payload bytes.\n    pub(crate) fn encode(&self) -> (i64, Vec<u8>) {\n        match self {\n";
    for r in rows {
        let c = camel(&r.name);
        match (r.arity.as_str(), r.record.as_str()) {
            ("NONE", _) => writeln!(s, "            Message::{c} => (0, Vec::new()),").unwrap(),
            ("MANY", "char") => writeln!(s, "            Message::{c}(t) => (t.len() as i64, t.as_bytes().to_vec()),").unwrap(),
            ("ONE", _) => writeln!(s, "            Message::{c}(r) => (1, crate::transport::bytes_of(std::slice::from_ref(r)).to_vec()),").unwrap(),
            _ => writeln!(s, "            Message::{c}(v) => (v.len() as i64, crate::transport::bytes_of(v).to_vec()),").unwrap(),
        }
    }
    s += "        }\n    }\n\n    /// The message of `kind` from `count` records in `bytes` (checked by the caller).\n    pub(crate) fn decode(kind: Kind, bytes: &[u8]) -> Message {\n        match kind {\n";
    for r in rows {
        let c = camel(&r.name);
        match (r.arity.as_str(), r.record.as_str()) {
            ("NONE", _) => writeln!(s, "            Kind::{c} => Message::{c},").unwrap(),
            ("MANY", "char") => writeln!(s, "            Kind::{c} => Message::{c}(String::from_utf8_lossy(bytes).into_owned()),").unwrap(),
            ("ONE", t) => writeln!(s, "            Kind::{c} => Message::{c}(crate::transport::records::<wire::{t}>(bytes)[0]),").unwrap(),
            (_, t) => writeln!(s, "            Kind::{c} => Message::{c}(crate::transport::records::<wire::{t}>(bytes)),").unwrap(),
        }
    }
    s += "        }\n    }\n}\n";
    // Every record type of the table may cross the wire as bytes.
    let mut seen = Vec::new();
    for r in rows {
        if r.arity != "NONE" && r.record != "char" && !seen.contains(&r.record) {
            writeln!(
                s,
                "\n// SAFETY: a bindgen struct of slm_couple.h: plain data, no pointers.\nunsafe impl crate::transport::Record for wire::{} {{}}",
                r.record
            )
            .unwrap();
            seen.push(r.record.clone());
        }
    }
    s
}
