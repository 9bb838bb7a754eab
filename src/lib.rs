pub use manikin_bspline as bspline;
