//! Wavefront OBJ: a fixed-format writer (same bytes every run) and a tolerant reader
//! (`v` and `f` lines; polygons fan-triangulated; other statements ignored).
use super::error::ObjectError;
use super::mesh::TriMesh;
use std::fmt::Write as _;
use std::path::Path;

/// Decimal places written for coordinates (1 micrometre).
pub const OBJ_DECIMALS: i32 = 6;

fn fmt_coord(out: &mut String, x: f64) {
    let s = format!("{:.*}", OBJ_DECIMALS as usize, x);
    // Never write "-0.000000".
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        out.push_str(&format!("{:.*}", OBJ_DECIMALS as usize, 0.0));
    } else {
        out.push_str(&s);
    }
}

/// The OBJ text of a mesh, with a comment header.
pub fn to_obj_string(mesh: &TriMesh, comment: &str) -> String {
    let mut out = String::new();
    for line in comment.lines() {
        let _ = writeln!(out, "# {line}");
    }
    for v in &mesh.vertices {
        out.push('v');
        for &c in v {
            out.push(' ');
            fmt_coord(&mut out, c);
        }
        out.push('\n');
    }
    for f in &mesh.faces {
        let _ = writeln!(out, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    out
}

/// Writes a mesh as OBJ.
pub fn write_obj(path: &Path, mesh: &TriMesh, comment: &str) -> Result<(), ObjectError> {
    std::fs::write(path, to_obj_string(mesh, comment)).map_err(|source| ObjectError::Io { path: path.to_path_buf(), source })
}

/// Parses OBJ text; `path` only names the file in errors.
pub fn parse_obj(text: &str, path: &Path) -> Result<TriMesh, ObjectError> {
    let err = |line: usize, message: String| ObjectError::Obj { path: path.to_path_buf(), line, message };
    let mut mesh = TriMesh::default();
    for (n, raw) in text.lines().enumerate() {
        let line_no = n + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        let mut tok = line.split_whitespace();
        match tok.next() {
            Some("v") => {
                let vals: Vec<&str> = tok.collect();
                if vals.len() < 3 {
                    return Err(err(line_no, format!("vertex needs 3 coordinates, found {}", vals.len())));
                }
                let mut p = [0.0; 3];
                for (slot, s) in p.iter_mut().zip(&vals) {
                    *slot = s.parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| err(line_no, format!("bad vertex coordinate '{s}'")))?;
                }
                mesh.vertices.push(p);
            }
            Some("f") => {
                let mut idx = Vec::new();
                for t in tok {
                    let first = t.split('/').next().unwrap_or("");
                    let i: i64 = first.parse().map_err(|_| err(line_no, format!("bad face index '{t}'")))?;
                    let nv = mesh.vertices.len() as i64;
                    let resolved = if i > 0 { i - 1 } else { nv + i };
                    if i == 0 || resolved < 0 || resolved >= nv {
                        return Err(err(line_no, format!("face index {i} out of range (1..={nv} vertices so far)")));
                    }
                    idx.push(resolved as u32);
                }
                if idx.len() < 3 {
                    return Err(err(line_no, format!("face needs at least 3 vertices, found {}", idx.len())));
                }
                for k in 1..idx.len() - 1 {
                    mesh.faces.push([idx[0], idx[k], idx[k + 1]]);
                }
            }
            _ => {}
        }
    }
    if mesh.faces.is_empty() {
        return Err(err(text.lines().count(), "no faces in OBJ file".to_string()));
    }
    Ok(mesh)
}

/// Reads an OBJ file.
pub fn read_obj(path: &Path) -> Result<TriMesh, ObjectError> {
    let text = std::fs::read_to_string(path).map_err(|source| ObjectError::Io { path: path.to_path_buf(), source })?;
    parse_obj(&text, path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::shapes;

    #[test]
    fn round_trip_is_exact_after_rounding() {
        let mut m = shapes::cylinder(0.0123456789, 0.05, 12);
        m.round_to(OBJ_DECIMALS);
        let text = to_obj_string(&m, "test\nmesh");
        assert!(text.starts_with("# test\n# mesh\nv "));
        assert!(!text.contains("-0.000000"));
        let back = parse_obj(&text, Path::new("t.obj")).unwrap();
        assert_eq!(back, m);
    }

    #[test]
    fn reader_handles_slashes_negative_indices_and_quads() {
        let text = "o q\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1/1/1 2//1 -2 -1\n";
        let m = parse_obj(text, Path::new("q.obj")).unwrap();
        assert_eq!(m.faces, vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn errors_name_the_line() {
        let e = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 x\n", Path::new("bad.obj")).unwrap_err();
        assert_eq!(e.to_string(), "bad.obj:3: bad vertex coordinate 'x'");
        let e = parse_obj("v 0 0 0\nf 1 2 3\n", Path::new("bad.obj")).unwrap_err();
        assert!(e.to_string().starts_with("bad.obj:2: face index 2 out of range"));
    }
}
