//! File formats and pictures for petal meshes.
//!
//! * [`triangle`]: Jonathan Shewchuk's Triangle formats, `.node`, `.ele`,
//!   `.poly`, `.edge`, `.neigh`, read and written as Triangle documents them
//!   (attributes, boundary markers, `#` comments, numbering from 0 or 1
//!   detected from the first index). Errors name the file, the line and what
//!   was expected.
//! * [`svg`]: an SVG picture of a mesh that works at any coordinate scale.
//! * [`stats`]: Triangle-style quality statistics (`-V`).
//!
//! ```
//! use petal_io::triangle::{parse_node, NodeFile};
//! let text = "# a square\n4 2 0 1\n1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n";
//! let node: NodeFile = parse_node(text, "square.node").unwrap();
//! assert_eq!(node.first_index, 1);
//! assert_eq!(node.points.len(), 4);
//! assert_eq!(node.markers.as_deref(), Some(&[1, 1, 1, 1][..]));
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod stats;
pub mod svg;
pub mod triangle;

/// The point of a vertex handle just read from `mesh` by one of its own
/// iterators, so live by construction.
pub(crate) fn point(mesh: &petal_mesh::Mesh, v: petal_mesh::VertexId) -> petal_mesh::DVec2 {
    mesh.position(v)
        .expect("a handle read from this mesh is live")
}

/// An error reading or writing a file.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The text does not follow the format. `line` counts from 1; 0 means
    /// the end of the file was reached too early.
    #[error("{file}:{line}: {message}")]
    Parse {
        /// The file's name.
        file: String,
        /// The line, from 1 (0: the end of the file came too early).
        line: usize,
        /// What was expected there.
        message: String,
    },
    /// Reading or writing the file failed.
    #[error("{file}: {source}")]
    Io {
        /// The file's name.
        file: String,
        /// The system's error.
        source: std::io::Error,
    },
}

impl IoError {
    pub(crate) fn parse(file: &str, line: usize, message: impl Into<String>) -> IoError {
        IoError::Parse {
            file: file.to_string(),
            line,
            message: message.into(),
        }
    }
}
