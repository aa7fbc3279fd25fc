//! Where an installed POV-Ray keeps its include files, so that a scene that says
//! `#include "textures.inc"` loads without flags on a machine that has POV-Ray.
//!
//! POV-Ray itself finds them through the `Library_Path` entries of its `povray.ini`: the file
//! named by `POVINI` or else the user's (`~/.povray/3.7/povray.ini`), then the system's
//! (`/etc/povray/3.7/povray.ini`, `/usr/local/etc/povray/3.7/povray.ini`). Prism reads the same
//! entries, after the folders named by `PRISM_INCLUDE_PATH` (separated as `PATH` is).

use std::path::{Path, PathBuf};

/// A folder searched for include files, and what named it (for `--explain` and for the error
/// that says where Prism looked).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LibraryPath {
    pub dir: PathBuf,
    pub origin: String,
}

/// The environment variable naming extra include folders.
pub const ENV_VAR: &str = "PRISM_INCLUDE_PATH";

/// The include folders of this machine: `PRISM_INCLUDE_PATH`'s, then POV-Ray's `povray.ini`
/// entries (the user's file, then the system's). Folders that do not exist are left out, and a
/// folder named twice is kept once, where it was first named.
pub fn discover() -> Vec<LibraryPath> {
    let home = std::env::var_os("HOME").map(PathBuf::from);
    let mut inis: Vec<PathBuf> = Vec::new();
    match std::env::var_os("POVINI") {
        Some(p) => inis.push(PathBuf::from(p)),
        None => {
            if let Some(h) = &home {
                inis.push(h.join(".povray/3.7/povray.ini"));
            }
        }
    }
    inis.push(PathBuf::from("/etc/povray/3.7/povray.ini"));
    inis.push(PathBuf::from("/usr/local/etc/povray/3.7/povray.ini"));
    let env = std::env::var_os(ENV_VAR);
    let mut out = Vec::new();
    if let Some(v) = &env {
        for dir in std::env::split_paths(v).filter(|d| !d.as_os_str().is_empty()) {
            out.push(LibraryPath {
                dir,
                origin: ENV_VAR.to_string(),
            });
        }
    }
    for ini in inis {
        if let Ok(text) = std::fs::read_to_string(&ini) {
            let base = ini.parent().unwrap_or(Path::new("/"));
            for dir in library_paths_in_ini(&text) {
                out.push(LibraryPath {
                    dir: expand(&dir, base, home.as_deref()),
                    origin: format!("Library_Path in {}", ini.display()),
                });
            }
        }
    }
    let mut seen = std::collections::HashSet::new();
    out.retain(|p| p.dir.is_dir() && seen.insert(p.dir.clone()));
    out
}

/// The `Library_Path` values of an ini file's text (`Library_Path=DIR` in any case, quoted or
/// not, and the switch form `+LDIR`), in order. Comments start with `;`.
pub fn library_paths_in_ini(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in text.lines() {
        let line = strip_comment(line).trim();
        let value = if let Some((key, value)) = line.split_once('=') {
            if !key.trim().eq_ignore_ascii_case("library_path") {
                continue;
            }
            value.trim()
        } else if let Some(rest) = line.strip_prefix("+L").or_else(|| line.strip_prefix("+l")) {
            rest.trim()
        } else {
            continue;
        };
        let value = value
            .strip_prefix('"')
            .and_then(|v| v.strip_suffix('"'))
            .unwrap_or(value);
        if !value.is_empty() {
            out.push(value.to_string());
        }
    }
    out
}

/// A line without its `;` comment (a `;` inside double quotes is part of the value).
fn strip_comment(line: &str) -> &str {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '"' => quoted = !quoted,
            ';' if !quoted => return &line[..i],
            _ => {}
        }
    }
    line
}

/// A folder named in an ini file: `~/` is the home folder, a relative path is taken from the
/// ini file's own folder.
fn expand(dir: &str, base: &Path, home: Option<&Path>) -> PathBuf {
    if let (Some(rest), Some(h)) = (dir.strip_prefix("~/"), home) {
        return h.join(rest);
    }
    let p = PathBuf::from(dir);
    if p.is_absolute() { p } else { base.join(p) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_library_paths_as_povray_writes_them() {
        let ini = "; POV-Ray's ini\nWidth = 800\nLibrary_Path=\"/usr/share/povray-3.7\"\n\
                   library_path = /opt/inc ; a comment\n+L/x/y\nLibrary_Path=\"/a;b\"\n\
                   ;Library_Path=/commented\n[Section]\nOutput_File_Type=N8 ;; (+/-Ftype)\n";
        assert_eq!(
            library_paths_in_ini(ini),
            ["/usr/share/povray-3.7", "/opt/inc", "/x/y", "/a;b"]
        );
    }

    #[test]
    fn relative_and_home_paths_expand() {
        let base = Path::new("/etc/povray/3.7");
        assert_eq!(
            expand("include", base, Some(Path::new("/home/u"))),
            PathBuf::from("/etc/povray/3.7/include")
        );
        assert_eq!(
            expand("~/inc", base, Some(Path::new("/home/u"))),
            PathBuf::from("/home/u/inc")
        );
        assert_eq!(expand("/abs", base, None), PathBuf::from("/abs"));
    }
}
