//! Loading scenarios from files or presets, and writing outputs.

use mrarm_core::error::{SimError, SimResult};
use mrarm_core::presets;
use mrarm_core::{Model, Scenario};
use std::path::{Path, PathBuf};

/// Where a scenario came from: its relative paths resolve against it.
pub enum Origin {
    /// A file in this directory.
    Dir(PathBuf),
    /// An embedded preset.
    Embedded,
}

impl Origin {
    /// Reads a data file named inside the scenario.
    pub fn read(&self, path: &str) -> SimResult<String> {
        match self {
            Origin::Embedded => presets::read_data(path),
            Origin::Dir(dir) => {
                let full = dir.join(path);
                std::fs::read_to_string(&full).map_err(|e| SimError::Data {
                    file: full.display().to_string(),
                    line: None,
                    message: format!("cannot read: {e}"),
                })
            }
        }
    }
}

/// Loads a scenario by path, or by preset name when no such file exists, with overrides.
pub fn load_scenario(arg: &str, overrides: &[String]) -> SimResult<(Scenario, Origin)> {
    let path = Path::new(arg);
    if path.is_file() {
        let text = std::fs::read_to_string(path).map_err(|e| SimError::Parse {
            file: arg.to_string(),
            message: format!("cannot read: {e}"),
        })?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let s = Scenario::from_toml_with_overrides(&text, arg, overrides)?;
        return Ok((s, Origin::Dir(dir)));
    }
    if let Some(p) = presets::find(arg) {
        let s =
            Scenario::from_toml_with_overrides(p.text, &format!("preset {}", p.name), overrides)?;
        return Ok((s, Origin::Embedded));
    }
    Err(SimError::Parse {
        file: arg.to_string(),
        message: format!(
            "no such file, and no preset of that name (presets: {})",
            presets::PRESETS
                .iter()
                .map(|p| p.name)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })
}

/// Loads a scenario and builds its model.
pub fn load_model(arg: &str, overrides: &[String]) -> SimResult<Model> {
    let (s, origin) = load_scenario(arg, overrides)?;
    Model::build(&s, &|p| origin.read(p))
}

/// Writes text to a file, naming it on failure.
pub fn write_file(path: &Path, text: &str) -> SimResult<()> {
    let file = Atomic::create(path)?;
    std::fs::write(file.target(), text).map_err(|e| io_error(file.target(), e))?;
    file.commit()
}

fn io_error(path: &Path, e: std::io::Error) -> SimError {
    SimError::Io {
        file: path.display().to_string(),
        message: e.to_string(),
    }
}

/// A file written under a temporary name beside its final one and renamed when complete, so a
/// killed run never leaves a truncated file under the final name. A path that is there and is not
/// a regular file (`/dev/null`, `/dev/stdout`, a named pipe, a symbolic link) is written in place:
/// a rename would replace it with a plain file.
struct Atomic {
    tmp: Option<PathBuf>,
    path: PathBuf,
}

impl Atomic {
    fn create(path: &Path) -> SimResult<Atomic> {
        let in_place = std::fs::symlink_metadata(path).is_ok_and(|m| !m.file_type().is_file());
        let tmp = (!in_place).then(|| {
            let mut name = path.file_name().unwrap_or_default().to_os_string();
            name.push(".tmp");
            path.with_file_name(name)
        });
        Ok(Atomic {
            tmp,
            path: path.to_path_buf(),
        })
    }

    /// Where the text goes until [`Atomic::commit`].
    fn target(&self) -> &Path {
        self.tmp.as_deref().unwrap_or(&self.path)
    }

    fn commit(self) -> SimResult<()> {
        match &self.tmp {
            Some(tmp) => std::fs::rename(tmp, &self.path).map_err(|e| io_error(&self.path, e)),
            None => Ok(()),
        }
    }
}

/// A CSV file written row by row as a run makes its samples (through the `csv` crate), under a
/// temporary name until [`CsvFile::finish`].
pub struct CsvFile {
    file: Atomic,
    writer: csv::Writer<std::io::BufWriter<std::fs::File>>,
    field: String,
}

impl CsvFile {
    /// Creates the file and writes the header.
    pub fn create<H: AsRef<str>>(path: &Path, header: &[H]) -> SimResult<CsvFile> {
        let file = Atomic::create(path)?;
        let f = std::fs::File::create(file.target()).map_err(|e| io_error(file.target(), e))?;
        let mut writer = csv::Writer::from_writer(std::io::BufWriter::new(f));
        writer
            .write_record(header.iter().map(|h| h.as_ref()))
            .map_err(|e| io_error(file.target(), e.into()))?;
        Ok(CsvFile {
            file,
            writer,
            field: String::new(),
        })
    }

    /// Writes one row of numbers (shortest round-trip form).
    pub fn row(&mut self, values: impl IntoIterator<Item = f64>) -> SimResult<()> {
        use std::fmt::Write as _;
        for v in values {
            self.field.clear();
            let _ = write!(self.field, "{v}");
            self.writer
                .write_field(&self.field)
                .map_err(|e| io_error(self.file.target(), e.into()))?;
        }
        self.writer
            .write_record(None::<&[u8]>)
            .map_err(|e| io_error(self.file.target(), e.into()))
    }

    /// Flushes the file and gives it its final name.
    pub fn finish(mut self) -> SimResult<()> {
        self.writer
            .flush()
            .map_err(|e| io_error(self.file.target(), e))?;
        drop(self.writer);
        self.file.commit()
    }
}

/// CSV text (the core's writer, which the apps' exports use too).
pub use mrarm_core::numerics::table_csv::csv_text;
