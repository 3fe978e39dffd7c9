//! Test helpers: instances of the registered models driven through the safe
//! layer, addressed by variable name.
#![allow(dead_code)]

use eapf_fmu::fmi::logger::Logger;
use eapf_fmu::fmi::table::Fmi3Item;
use eapf_fmu::fmi::{FmiVersion, Instance, Interface, ModelEntry};
use eapf_fmu::{fmi2, fmi3, models};

/// The registered model `id`.
pub fn entry(id: &str) -> &'static ModelEntry {
    models::registry()
        .iter()
        .find(|e| e.identifier == id)
        .unwrap_or_else(|| panic!("no model {id}"))
}

/// A fresh instance of model `id` for FMI `version` and `interface`.
pub fn instance_of(id: &str, version: FmiVersion, interface: Interface) -> Instance {
    let e = entry(id);
    let token = match version {
        FmiVersion::V2 => fmi2::xml::guid_of(e),
        FmiVersion::V3 => fmi3::xml::token_of(e),
    };
    Instance::new(e, token, version, interface, Logger::silent("test"))
}

/// A fresh FMI 2.0 co-simulation instance of model `id`.
pub fn instance(id: &str) -> Instance {
    instance_of(id, FmiVersion::V2, Interface::CoSimulation)
}

/// Value references of `name` in `version`: an array name gives all its
/// FMI 2.0 scalars (FMI 2.0) or the array / its element scalars (FMI 3.0);
/// `name[i]` gives one element.
pub fn vrs(e: &ModelEntry, version: FmiVersion, name: &str) -> Vec<u32> {
    // "q[3]" -> ("q", 2); "der(q[3])" -> ("der(q)", 2); "q" -> ("q", none).
    let (inner, wrap) = match name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        Some(n) => (n, true),
        None => (name, false),
    };
    let (base, index) = match inner.strip_suffix(']').and_then(|n| n.rsplit_once('[')) {
        Some((b, i)) => (b, Some(i.parse::<usize>().unwrap() - 1)),
        None => (inner, None),
    };
    let base = if wrap {
        format!("der({base})")
    } else {
        base.to_string()
    };
    let v = e
        .table
        .find(&base)
        .unwrap_or_else(|| panic!("{}: no variable {base}", e.identifier));
    match (version, index) {
        (_, Some(i)) => vec![v.vr + i as u32],
        (FmiVersion::V2, None) => v.vrs().collect(),
        (FmiVersion::V3, None) => match e.table.fmi3_item(v.vr) {
            Some(Fmi3Item::Whole(_)) => vec![v.vr],
            _ => v.vrs().collect(),
        },
    }
}

/// Name-based access on an instance (panics on refusal: tests of behaviour).
pub trait ByName {
    /// Value references of `name`.
    fn vrs(&self, name: &str) -> Vec<u32>;
    /// Sets Float64 values of `name`.
    fn set_reals(&mut self, name: &str, xs: &[f64]);
    /// Sets an Int32.
    fn set_int(&mut self, name: &str, x: i32);
    /// Sets a Boolean.
    fn set_flag(&mut self, name: &str, x: bool);
    /// Float64 values of `name`.
    fn reals(&mut self, name: &str) -> Vec<f64>;
    /// The Int32 `name`.
    fn int(&mut self, name: &str) -> i32;
}

impl ByName for Instance {
    fn vrs(&self, name: &str) -> Vec<u32> {
        vrs(self.entry(), self.version(), name)
    }
    fn set_reals(&mut self, name: &str, xs: &[f64]) {
        let v = ByName::vrs(self, name);
        // FMI 3.0 has no value reference for one element of an array:
        // read the array, change the element, write it back.
        let element_of_array = name.ends_with(']')
            && !matches!(
                self.entry().table.fmi3_item(v[0]),
                Some(Fmi3Item::Element(..))
            );
        if self.version() == FmiVersion::V3 && element_of_array {
            let (i, e) = self.entry().table.scalar_at(v[0]).unwrap();
            let array = self.entry().table.get(i);
            let (array_vr, array_name) = (array.vr, array.name.clone());
            let mut all = self.reals(&array_name);
            all[e] = xs[0];
            self.set_float64(&[array_vr], &all)
                .unwrap_or_else(|err| panic!("set {name}: {err}"));
            return;
        }
        self.set_float64(&v, xs)
            .unwrap_or_else(|e| panic!("set {name}: {e}"));
    }
    fn set_int(&mut self, name: &str, x: i32) {
        let v = ByName::vrs(self, name);
        self.set_int32(&v, &[x])
            .unwrap_or_else(|e| panic!("set {name}: {e}"));
    }
    fn set_flag(&mut self, name: &str, x: bool) {
        let v = ByName::vrs(self, name);
        self.set_boolean(&v, &[x])
            .unwrap_or_else(|e| panic!("set {name}: {e}"));
    }
    fn reals(&mut self, name: &str) -> Vec<f64> {
        let v = ByName::vrs(self, name);
        let n = v
            .iter()
            .map(|vr| match self.version() {
                FmiVersion::V2 => 1,
                FmiVersion::V3 => match self.entry().table.fmi3_item(*vr) {
                    Some(Fmi3Item::Whole(i)) => self.entry().table.get(i).len,
                    _ => 1,
                },
            })
            .sum();
        let mut out = vec![0.0; n];
        self.get_float64(&v, &mut out)
            .unwrap_or_else(|e| panic!("get {name}: {e}"));
        out
    }
    fn int(&mut self, name: &str) -> i32 {
        let v = ByName::vrs(self, name);
        let mut out = [0];
        self.get_int32(&v, &mut out)
            .unwrap_or_else(|e| panic!("get {name}: {e}"));
        out[0]
    }
}
