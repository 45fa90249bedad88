//! Building the tensors of a surface: from a triangle mesh ([`mesh`], with OBJ and STL
//! readers), from any parametric surface by Gauss–Legendre quadrature ([`parametric`]), and the
//! built-in shapes of paper 000, Appendix B: flat plates ([`flat`]), the four-quadrant billowed
//! square sail ([`square`]) and the billowed circular sail in closed form ([`circular`]).

pub mod circular;
pub mod flat;
pub mod mesh;
pub mod parametric;
pub mod square;

pub use circular::{circular_billowed, circular_billowed_quadrature, CircularBillowed};
pub use flat::{flat_plate, flat_rectangle};
pub use mesh::TriangleMesh;
pub use parametric::{ParametricSurface, Quadrature};
pub use square::{four_quadrant, four_quadrant_mesh, quadrant, Quadrant};
