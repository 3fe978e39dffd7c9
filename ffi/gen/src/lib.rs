//! The C face of `eapf-ffi`, generated from its Rust sources.
//!
//! 1. **`float` twins** (`ffi/src/float/*.rs`). The `double` exports are
//!    written by hand, once, as thin calls into precision-generic
//!    implementations. For each one that mentions `f64` (or an ABI
//!    type alias of an `f64` instantiation, such as `eapf_model_t` =
//!    `EapfModel<f64>`), a twin `eapf_xxx_f32` is made by rewriting the parsed
//!    function (`syn`): every `f64` identifier becomes `f32` and every such
//!    alias its `float` alias (`eapf_model_f32_t`). The twin's `use` items are
//!    the module's, rewritten the same way; the output is printed by
//!    `prettyplease` (deterministic, independent of the installed rustfmt).
//! 2. **Headers** (`ffi/include/eapf.h`, `ffi/include/eapf_f32.h`), by cbindgen
//!    (a pinned library version, see `Cargo.toml`) over the sources with the
//!    fresh twins, configured by `ffi/cbindgen.toml` plus what is computed
//!    here: generic instantiations named as in C (`EapfModel_f64` →
//!    `eapf_model`, whose typedef is `eapf_model_t`), enumeration carriers
//!    shown as their enumeration (`Code_eapf_shape_t` → `eapf_shape_t`), and
//!    the split of the two headers (`eapf.h`: every shared type and constant
//!    and the `double` API; `eapf_f32.h`: the `float` structs and functions).
//!
//! `cargo run -p eapf-ffi-gen` writes the files; `-- --check` fails when a
//! committed one differs; the crate's test does the same.

use proc_macro2::{Ident, Span};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use syn::visit_mut::VisitMut;

/// A generated file: its path relative to the repository root and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Generated {
    /// Path relative to the repository root.
    pub path: PathBuf,
    /// Contents.
    pub text: String,
}

/// The repository root (this crate lives in `ffi/gen`).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

const SRC: &str = "ffi/src";
const TWINS: &str = "float";
const HEADER: &str = "ffi/include/eapf.h";
const HEADER_F32: &str = "ffi/include/eapf_f32.h";

/// What the sources declare that the generation needs.
#[derive(Debug, Default)]
struct Facts {
    /// `eapf_x_t` → `eapf_x_f32_t` for every alias pair `G<f64>` / `G<f32>`.
    twin_alias: BTreeMap<String, String>,
    /// Generic instantiation as cbindgen names it (`EapfModel_f64`) → C tag (`eapf_model`).
    tags: BTreeMap<String, String>,
    /// Every `#[repr(u32)]` enumeration of the C face (`eapf_shape_t`, …).
    enums: Vec<String>,
    /// Every `double` export with a twin, and its twin's name.
    twinned: Vec<(String, String)>,
    /// Every export without a twin (no `double` in its signature).
    untwinned: Vec<String>,
    /// The module (file stem) of every export and ABI alias.
    module_of: BTreeMap<String, String>,
}

fn parse(path: &Path) -> Result<syn::File, String> {
    let text = fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    syn::parse_file(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The `double` modules of `ffi/src` (every `*.rs` but the generated twins), sorted.
fn modules(root: &Path) -> Result<Vec<(String, syn::File)>, String> {
    let mut out = Vec::new();
    let dir = root.join(SRC);
    let mut paths: Vec<PathBuf> = fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
        .collect();
    paths.sort();
    for p in paths {
        let stem = p
            .file_stem()
            .unwrap_or_default()
            .to_string_lossy()
            .into_owned();
        out.push((stem, parse(&p)?));
    }
    Ok(out)
}

/// `G<f64>` → (`G`, `f64`) for a one-argument generic path type.
fn instantiation(ty: &syn::Type) -> Option<(String, String)> {
    let syn::Type::Path(p) = ty else { return None };
    let seg = p.path.segments.last()?;
    let syn::PathArguments::AngleBracketed(a) = &seg.arguments else {
        return None;
    };
    if a.args.len() != 1 {
        return None;
    }
    let syn::GenericArgument::Type(syn::Type::Path(arg)) = a.args.first()? else {
        return None;
    };
    let prec = arg.path.get_ident()?.to_string();
    (prec == "f64" || prec == "f32").then(|| (seg.ident.to_string(), prec))
}

fn is_export(f: &syn::ItemFn) -> bool {
    let no_mangle = f.attrs.iter().any(|a| {
        a.path().is_ident("no_mangle")
            || (a.path().is_ident("unsafe")
                && a.parse_args::<syn::Path>()
                    .is_ok_and(|p| p.is_ident("no_mangle")))
    });
    let extern_c = f
        .sig
        .abi
        .as_ref()
        .and_then(|a| a.name.as_ref())
        .is_some_and(|n| n.value() == "C");
    no_mangle && extern_c
}

fn is_repr_u32(attrs: &[syn::Attribute]) -> bool {
    attrs
        .iter()
        .any(|a| a.path().is_ident("repr") && a.parse_args::<Ident>().is_ok_and(|i| i == "u32"))
}

/// Whether a token stream mentions `f64` or a twinned alias.
fn mentions_double(tokens: proc_macro2::TokenStream, aliases: &BTreeMap<String, String>) -> bool {
    tokens.into_iter().any(|t| match t {
        proc_macro2::TokenTree::Ident(i) => i == "f64" || aliases.contains_key(&i.to_string()),
        proc_macro2::TokenTree::Group(g) => mentions_double(g.stream(), aliases),
        _ => false,
    })
}

/// `EapfModel` → `eapf_model`: the C tag of a generic ABI type from its `f64` alias.
fn tag_of(alias: &str) -> String {
    alias.strip_suffix("_t").unwrap_or(alias).to_string()
}

fn facts(mods: &[(String, syn::File)]) -> Result<Facts, String> {
    let mut f = Facts::default();
    // Aliases first (a module may use another's).
    let mut by_target: BTreeMap<(String, String), String> = BTreeMap::new();
    for (stem, file) in mods {
        for item in &file.items {
            if let syn::Item::Type(t) = item {
                if let Some(inst) = instantiation(&t.ty) {
                    by_target.insert(inst, t.ident.to_string());
                    f.module_of.insert(t.ident.to_string(), stem.clone());
                }
            }
        }
    }
    for ((generic, prec), alias) in &by_target {
        f.tags.insert(format!("{generic}_{prec}"), tag_of(alias));
        if prec == "f64" {
            let twin = by_target
                .get(&(generic.clone(), "f32".to_string()))
                .ok_or_else(|| format!("`{alias}` = {generic}<f64> has no `float` alias"))?;
            f.twin_alias.insert(alias.clone(), twin.clone());
        }
    }
    for (stem, file) in mods {
        for item in &file.items {
            match item {
                syn::Item::Enum(e) if is_repr_u32(&e.attrs) => {
                    f.enums.push(e.ident.to_string());
                }
                syn::Item::Fn(func) if is_export(func) => {
                    let name = func.sig.ident.to_string();
                    f.module_of.insert(name.clone(), stem.clone());
                    // Signature or body: `eapf_model_storage` names `eapf_model_t` only inside.
                    if mentions_double(quote::quote!(#func), &f.twin_alias) {
                        f.twinned.push((name.clone(), format!("{name}_f32")));
                    } else {
                        f.untwinned.push(name);
                    }
                }
                _ => {}
            }
        }
    }
    Ok(f)
}

/// Rewrites `f64` → `f32` and every twinned alias to its `float` alias.
struct ToFloat<'a> {
    aliases: &'a BTreeMap<String, String>,
    error: Option<String>,
}

impl VisitMut for ToFloat<'_> {
    fn visit_ident_mut(&mut self, i: &mut Ident) {
        if i == "f64" {
            *i = Ident::new("f32", i.span());
        } else if let Some(t) = self.aliases.get(&i.to_string()) {
            *i = Ident::new(t, i.span());
        }
    }
    fn visit_lit_float_mut(&mut self, l: &mut syn::LitFloat) {
        if !l.suffix().is_empty() {
            self.error = Some(format!("suffixed float literal `{l}` in an export"));
        }
    }
}

fn doc(text: &str) -> syn::Attribute {
    syn::parse_quote!(#[doc = #text])
}

/// The `float` twin of one `double` export.
fn twin(f: &syn::ItemFn, aliases: &BTreeMap<String, String>) -> Result<syn::ItemFn, String> {
    let mut t = f.clone();
    let name = f.sig.ident.to_string();
    t.attrs.retain(|a| !a.path().is_ident("doc"));
    t.attrs.insert(
        0,
        doc(&format!(
            " `float` twin of `{name}` (same contract, `float` for `double`)."
        )),
    );
    t.sig.ident = Ident::new(&format!("{name}_f32"), Span::call_site());
    let mut v = ToFloat {
        aliases,
        error: None,
    };
    v.visit_signature_mut(&mut t.sig);
    v.visit_block_mut(&mut t.block);
    match v.error {
        Some(e) => Err(format!("{name}: {e}")),
        None => Ok(t),
    }
}

const TWIN_NOTE: &str = " Generated by `ffi/gen` (`cargo run -p eapf-ffi-gen`) from the `double` \
exports: do not edit.";

/// `ffi/src/float/<module>.rs` for every module with twinned exports, and its `mod.rs`.
fn twin_files(mods: &[(String, syn::File)], facts: &Facts) -> Result<Vec<Generated>, String> {
    let mut out = Vec::new();
    let mut names = Vec::new();
    for (stem, file) in mods {
        if stem == TWINS {
            continue;
        }
        let mut items: Vec<syn::Item> = Vec::new();
        let mut uses: Vec<syn::Item> = Vec::new();
        for item in &file.items {
            match item {
                syn::Item::Use(u) => {
                    let mut u = u.clone();
                    ToFloat {
                        aliases: &facts.twin_alias,
                        error: None,
                    }
                    .visit_item_use_mut(&mut u);
                    uses.push(syn::Item::Use(u));
                }
                syn::Item::Fn(f)
                    if is_export(f) && facts.twinned.iter().any(|(n, _)| f.sig.ident == n) =>
                {
                    items.push(syn::Item::Fn(twin(f, &facts.twin_alias)?));
                }
                _ => {}
            }
        }
        if items.is_empty() {
            continue;
        }
        let module = Ident::new(stem, Span::call_site());
        let head = format!(" The `float` twins of the exports of `crate::{stem}`.");
        let mut all: Vec<syn::Item> = vec![syn::parse_quote!(use crate::#module::*;)];
        all.extend(uses);
        all.extend(items);
        let file = syn::File {
            shebang: None,
            attrs: vec![
                syn::parse_quote!(#![doc = #head]),
                syn::parse_quote!(#![doc = ""]),
                syn::parse_quote!(#![doc = #TWIN_NOTE]),
                syn::parse_quote!(#![allow(unsafe_code, unused_imports)]),
            ],
            items: all,
        };
        out.push(Generated {
            path: Path::new(SRC).join(TWINS).join(format!("{stem}.rs")),
            text: prettyplease::unparse(&file),
        });
        names.push(module);
    }
    let head = " The `float` twins of the `double` exports, one module per module of the crate.";
    let file: syn::File = syn::parse_quote! {
        #![doc = #head]
        #![doc = ""]
        #![doc = #TWIN_NOTE]
        #(pub mod #names;)*
    };
    out.push(Generated {
        path: Path::new(SRC).join(TWINS).join("mod.rs"),
        text: prettyplease::unparse(&file),
    });
    Ok(out)
}

const FUZZ_API: &str = "ffi/fuzz/drivers";

/// `ffi/fuzz/drivers/{double,float}_api.rs`: each precision's functions and
/// types under the `double` names, so that the fuzz drivers are written once
/// for both precisions.
fn api_files(facts: &Facts) -> Vec<Generated> {
    let mut out = Vec::new();
    for float in [false, true] {
        let mut items: Vec<syn::Item> = Vec::new();
        let mut names: Vec<(&String, &String)> =
            facts.twinned.iter().map(|(d, t)| (d, t)).collect();
        names.extend(facts.twin_alias.iter());
        for (double, twin) in names {
            let stem = &facts.module_of[double];
            let module = Ident::new(stem, Span::call_site());
            let d = Ident::new(double, Span::call_site());
            let t = Ident::new(twin, Span::call_site());
            let is_fn = !double.ends_with("_t");
            items.push(match (float, is_fn) {
                (false, _) => syn::parse_quote!(pub use eapf::#module::#d;),
                (true, true) => syn::parse_quote!(pub use eapf::float::#module::#t as #d;),
                (true, false) => syn::parse_quote!(pub use eapf::#module::#t as #d;),
            });
        }
        let (name, what) = if float {
            ("float_api.rs", "`float`")
        } else {
            ("double_api.rs", "`double`")
        };
        let head = format!(
            " The {what} functions and types of the C ABI under the `double` names (for the \
             fuzz drivers, written once for both precisions)."
        );
        let file = syn::File {
            shebang: None,
            attrs: vec![
                syn::parse_quote!(#![doc = #head]),
                syn::parse_quote!(#![doc = ""]),
                syn::parse_quote!(#![doc = #TWIN_NOTE]),
                syn::parse_quote!(#![allow(unused_imports)]),
            ],
            items,
        };
        out.push(Generated {
            path: Path::new(FUZZ_API).join(name),
            text: prettyplease::unparse(&file),
        });
    }
    out
}

/// The cbindgen configuration of one header.
fn config(root: &Path, facts: &Facts, float: bool) -> Result<cbindgen::Config, String> {
    let path = root.join("ffi/cbindgen.toml");
    let mut c =
        cbindgen::Config::from_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    for (inst, tag) in &facts.tags {
        c.export.rename.insert(inst.clone(), tag.clone());
    }
    for e in &facts.enums {
        let carrier = format!("Code_{e}");
        c.export.rename.insert(carrier.clone(), e.clone());
        c.export.exclude.push(carrier);
        c.export.include.push(e.clone());
    }
    c.export.exclude.push("Code".into());
    if float {
        c.export
            .exclude
            .extend(facts.twinned.iter().map(|(n, _)| n.clone()));
        c.export.exclude.extend(facts.untwinned.iter().cloned());
        c.export.include.clear();
        c.export.item_types = vec![
            cbindgen::ItemType::Structs,
            cbindgen::ItemType::OpaqueItems,
            cbindgen::ItemType::Typedefs,
            cbindgen::ItemType::Functions,
        ];
        // The contract and every field's meaning are documented once, in eapf.h.
        c.documentation = false;
        c.include_guard = Some("EAPF_F32_H".into());
        c.header = Some(FLOAT_HEADER.into());
        c.after_includes = None;
        c.sys_includes.clear();
        c.includes = vec!["eapf.h".into()];
    } else {
        c.export
            .exclude
            .extend(facts.twinned.iter().map(|(_, t)| t.clone()));
    }
    Ok(c)
}

const FLOAT_HEADER: &str = "/*
 * eapf_f32.h: the `float` twins of the C ABI of eapf-core (library `eapf`).
 *
 * Every function `eapf_xxx_f32` here is `eapf_xxx` of eapf.h with `float` for
 * `double` and the `_f32` types and handles for the `double` ones: the same
 * arguments, checks, statuses and contract (see the top of eapf.h, which this
 * header includes). Handles of one precision are rejected by the other
 * (EAPF_ERR_BAD_HANDLE). Each struct `eapf_xxx_f32_t` has the fields of
 * `eapf_xxx_t` (documented there) in the same order, `float` for `double`.
 * For firmware on a single-precision FPU (Cortex-M4F), where `double` is
 * emulated in software.
 */";

fn header(stage_src: &Path, cfg: cbindgen::Config) -> Result<String, String> {
    let bindings = cbindgen::Builder::new()
        .with_config(cfg)
        .with_src(stage_src.join("lib.rs"))
        .generate()
        .map_err(|e| format!("cbindgen: {e}"))?;
    let mut buf = Vec::new();
    bindings.write(&mut buf);
    String::from_utf8(buf).map_err(|e| e.to_string())
}

/// Copies `ffi/src` to a fresh directory with the twins replaced by `twins`,
/// for cbindgen to parse (it reads files, and the committed twins may be stale).
fn stage(root: &Path, twins: &[Generated]) -> Result<PathBuf, String> {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0);
    let dir = std::env::temp_dir().join(format!("eapf-ffi-gen-{}-{nanos}", std::process::id()));
    let src = dir.join("src");
    fs::create_dir_all(src.join(TWINS)).map_err(|e| e.to_string())?;
    for entry in fs::read_dir(root.join(SRC)).map_err(|e| e.to_string())? {
        let p = entry.map_err(|e| e.to_string())?.path();
        if p.extension().is_some_and(|x| x == "rs") {
            fs::copy(&p, src.join(p.file_name().unwrap_or_default())).map_err(|e| e.to_string())?;
        }
    }
    for g in twins {
        fs::write(
            src.join(g.path.strip_prefix(SRC).unwrap_or(&g.path)),
            &g.text,
        )
        .map_err(|e| e.to_string())?;
    }
    Ok(src)
}

/// Every generated file, computed from the sources under `root`.
pub fn generate(root: &Path) -> Result<Vec<Generated>, String> {
    let mods = modules(root)?;
    let facts = facts(&mods)?;
    let mut out = twin_files(&mods, &facts)?;
    let src = stage(root, &out)?;
    out.extend(api_files(&facts));
    let result = (|| {
        let h = header(&src, config(root, &facts, false)?)?;
        let h32 = header(&src, config(root, &facts, true)?)?;
        Ok::<_, String>((h, h32))
    })();
    let _ = fs::remove_dir_all(src.parent().unwrap_or(&src));
    let (h, h32) = result?;
    out.push(Generated {
        path: HEADER.into(),
        text: h,
    });
    out.push(Generated {
        path: HEADER_F32.into(),
        text: h32,
    });
    Ok(out)
}

/// The generated files that differ from (or are missing in) the tree under `root`,
/// and the committed twins no generator run would write.
pub fn stale(root: &Path, files: &[Generated]) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = files
        .iter()
        .filter(|g| fs::read_to_string(root.join(&g.path)).ok().as_deref() != Some(&g.text))
        .map(|g| g.path.clone())
        .collect();
    if let Ok(dir) = fs::read_dir(root.join(SRC).join(TWINS)) {
        for e in dir.flatten() {
            let rel = Path::new(SRC).join(TWINS).join(e.file_name());
            if !files.iter().any(|g| g.path == rel) {
                out.push(rel);
            }
        }
    }
    out
}

/// Writes the files (and removes twins of modules that have none any more).
pub fn write(root: &Path, files: &[Generated]) -> Result<(), String> {
    let twins = root.join(SRC).join(TWINS);
    if let Ok(dir) = fs::read_dir(&twins) {
        for e in dir.flatten() {
            let rel = Path::new(SRC).join(TWINS).join(e.file_name());
            if !files.iter().any(|g| g.path == rel) {
                fs::remove_file(e.path()).map_err(|e| e.to_string())?;
            }
        }
    }
    for g in files {
        let p = root.join(&g.path);
        if let Some(d) = p.parent() {
            fs::create_dir_all(d).map_err(|e| e.to_string())?;
        }
        fs::write(&p, &g.text).map_err(|e| format!("{}: {e}", p.display()))?;
    }
    Ok(())
}

/// Lines and bytes of a text (for the size report).
pub fn size(text: &str) -> (usize, usize) {
    (text.lines().count(), text.len())
}

/// A short report of the generated headers' sizes: lines, bytes, functions,
/// and how many lines are documentation (`///`).
pub fn report(files: &[Generated]) -> String {
    let mut s = String::new();
    for g in files
        .iter()
        .filter(|g| g.path.extension().is_some_and(|x| x == "h"))
    {
        let (l, b) = size(&g.text);
        let docs = g
            .text
            .lines()
            .filter(|l| l.trim_start().starts_with("///"))
            .count();
        let functions = g
            .text
            .lines()
            .filter(|l| !l.starts_with([' ', '/', '#']) && l.contains("eapf_") && l.contains('('))
            .count();
        let _ = writeln!(
            s,
            "{}: {l} lines ({docs} of them documentation), {b} bytes, {functions} functions",
            g.path.display()
        );
    }
    s
}
