//! A `[damperN]` table is flat in the file (`model`, the mounting keys, the heating keys and the
//! selected model's keys side by side) but nested in memory ([`DamperConfig`]): this module reads
//! and writes that form. Each part deserialises straight into its core struct; a key that belongs
//! to a model other than the selected one is an error that says which model it belongs to.

use super::types::{DamperConfig, MountConfig};
use crate::damper::bingham::Bingham;
use crate::damper::bouc_wen::BoucWen;
use crate::damper::maxwell::Maxwell;
use crate::damper::thermal::Thermal;
use crate::damper::{Damper, DamperKind, DamperModel, Viscous};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The key that selects the model.
pub const MODEL_KEY: &str = "model";

/// The scenario-file name of a damper model (`"bouc-wen"`).
pub fn model_name(m: DamperModel) -> String {
    match toml::Value::try_from(m) {
        Ok(toml::Value::String(s)) => s,
        _ => format!("{m:?}"),
    }
}

fn table_of<T: Serialize>(part: &T) -> toml::Table {
    match toml::Value::try_from(part) {
        Ok(toml::Value::Table(t)) => t,
        _ => toml::Table::new(),
    }
}

/// The keys of the selected model's own parameters, with their default values.
pub fn model_keys(m: DamperModel) -> toml::Table {
    match DamperKind::default_of(m) {
        DamperKind::None => toml::Table::new(),
        DamperKind::Viscous(v) => table_of(&v),
        DamperKind::Bingham(b) => table_of(&b),
        DamperKind::BoucWen(b) => table_of(&b),
        DamperKind::Maxwell(mx) => table_of(&mx),
        DamperKind::RotaryShear(r) => table_of(&r),
    }
}

/// The keys every damper table has whatever its model (mounting and heating), with defaults.
pub fn common_keys() -> toml::Table {
    let mut t = table_of(&MountConfig::default());
    t.extend(table_of(&Thermal::default()));
    t
}

impl DamperConfig {
    /// The flat table as written in a scenario file.
    pub fn to_table(&self) -> toml::Table {
        let mut t = toml::Table::new();
        t.insert(
            MODEL_KEY.into(),
            toml::Value::String(model_name(self.model())),
        );
        t.extend(table_of(&self.mount));
        match &self.damper.kind {
            DamperKind::None => {}
            DamperKind::Viscous(v) => t.extend(table_of(v)),
            DamperKind::Bingham(b) => t.extend(table_of(b)),
            DamperKind::BoucWen(b) => t.extend(table_of(b)),
            DamperKind::Maxwell(m) => t.extend(table_of(m)),
            DamperKind::RotaryShear(r) => t.extend(table_of(r)),
        }
        t.extend(table_of(&self.damper.thermal));
        t
    }

    /// Reads the flat table; a missing `model` is `"bingham"`, missing keys take their defaults.
    pub fn from_table(mut t: toml::Table) -> Result<DamperConfig, String> {
        let model = match t.remove(MODEL_KEY) {
            None => DamperModel::default(),
            Some(v) => v.clone().try_into::<DamperModel>().map_err(|_| {
                format!(
                    "`model = {v}` is not a damper model: expected one of {}",
                    names(&DamperModel::ALL)
                )
            })?,
        };
        let (mount_keys, thermal_keys, own) = (
            table_of(&MountConfig::default()),
            table_of(&Thermal::default()),
            model_keys(model),
        );
        let (mut mount, mut thermal, mut params) =
            (toml::Table::new(), toml::Table::new(), toml::Table::new());
        for (k, v) in t {
            if mount_keys.contains_key(&k) {
                mount.insert(k, v);
            } else if thermal_keys.contains_key(&k) {
                thermal.insert(k, v);
            } else if own.contains_key(&k) {
                params.insert(k, v);
            } else {
                return Err(foreign_key(&k, model));
            }
        }
        let kind = match model {
            DamperModel::None => DamperKind::None,
            DamperModel::Viscous => DamperKind::Viscous(part::<Viscous>(params)?),
            DamperModel::Bingham => DamperKind::Bingham(part::<Bingham>(params)?),
            DamperModel::BoucWen => DamperKind::BoucWen(part::<BoucWen>(params)?),
            DamperModel::Maxwell => DamperKind::Maxwell(part::<Maxwell>(params)?),
            DamperModel::RotaryShear => {
                DamperKind::RotaryShear(part::<crate::damper::rotary_shear::RotaryShear>(params)?)
            }
        };
        Ok(DamperConfig {
            mount: part(mount)?,
            damper: Damper {
                kind,
                thermal: part(thermal)?,
            },
        })
    }
}

fn part<T: DeserializeOwned>(t: toml::Table) -> Result<T, String> {
    toml::Value::Table(t)
        .try_into()
        .map_err(|e: toml::de::Error| e.to_string().trim_end().to_string())
}

fn names(models: &[DamperModel]) -> String {
    models
        .iter()
        .map(|m| format!("\"{}\"", model_name(*m)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The error for key `k` that the selected model does not have.
fn foreign_key(k: &str, model: DamperModel) -> String {
    let owners: Vec<DamperModel> = DamperModel::ALL
        .into_iter()
        .filter(|m| model_keys(*m).contains_key(k))
        .collect();
    let own: Vec<String> = model_keys(model).keys().cloned().collect();
    let theirs = if own.is_empty() {
        "it has none of its own".to_string()
    } else {
        format!("its own keys are {}", own.join(", "))
    };
    if owners.is_empty() {
        format!(
            "unknown key `{k}` for damper model \"{}\" ({theirs}; every model also has {})",
            model_name(model),
            common_keys().keys().cloned().collect::<Vec<_>>().join(", ")
        )
    } else {
        format!(
            "`{k}` is a key of damper model {}, but this table's model is \"{}\" ({theirs}); \
             remove `{k}` or set `model`",
            names(&owners),
            model_name(model)
        )
    }
}

impl DamperKind {
    /// This damper switched to `model`: the valve-mode MR parameters carry over between
    /// `"bingham"` and `"maxwell"`; everything else takes the new model's defaults.
    pub fn switched_to(&self, model: DamperModel) -> DamperKind {
        if model == self.model() {
            return self.clone();
        }
        let mut next = DamperKind::default_of(model);
        if let (Some(old), Some(new)) = (self.bingham(), next.bingham_mut()) {
            *new = old.clone();
        }
        next
    }
}

impl Serialize for DamperConfig {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_table().serialize(s)
    }
}

impl<'de> Deserialize<'de> for DamperConfig {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let t = toml::Table::deserialize(d)?;
        DamperConfig::from_table(t).map_err(serde::de::Error::custom)
    }
}
