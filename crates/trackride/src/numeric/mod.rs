//! The numerical kernels the physics modules share: the linear-algebra wrapper (the one place
//! that touches nalgebra), the seeded random generator, polynomial roots, the Anderson
//! acceleration of fixed-point iterations and the run-time choice of vector instructions.

pub(crate) mod anderson;
pub mod linalg;
pub(crate) mod parallel;
pub mod rng;
pub mod roots;
pub(crate) mod simd;
