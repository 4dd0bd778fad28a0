/*!
\ingroup PkgAnisotropicGeodesicConcepts
\cgalConcept

The concept `ImplicitSurfaceOracleWithExactSign_3` refines `ImplicitSurfaceOracle_3` with an
evaluation in any number type, used by `CGAL::Anisotropic_geodesic::Side_of_implicit_surface_3`
to certify on which side of the iso-surface a point lies: first with interval arithmetic
(`CGAL::Interval_nt`), then, only when the interval contains 0, with an exact number type.

`evaluate()` must use only ring operations (`+`, `-`, `*`) and no comparison, so that it
is exact in an exact number type (polynomial oracles: sphere, torus, ellipsoid; a polynomial
user functor). Its value need not be `f - c` itself, only have the same sign everywhere in the
bounding box: the torus oracles, whose `f` involves square roots, evaluate the quartic
\f$ 4R^2(x^2+y^2) - (x^2+y^2+z^2+R^2-r^2)^2 \f$ instead.

\cgalRefines `ImplicitSurfaceOracle_3`

\cgalHasModel `CGAL::Anisotropic_geodesic::Implicit_sphere<Traits>`,
`CGAL::Anisotropic_geodesic::Implicit_torus<Traits>`,
`CGAL::Anisotropic_geodesic::Implicit_ellipsoid<Traits>`,
`CGAL::Anisotropic_geodesic::Implicit_surface_from_functor<Traits, F>` (when `F` is a polynomial
generic functor)
*/
class ImplicitSurfaceOracleWithExactSign_3
{
public:
  /// \name Operations
  /// @{

  /*!
  A value in `NT` whose sign is the sign of `f(x, y, z) - iso_value()` (positive inside),
  computed from `x`, `y`, `z` and the oracle's parameters (converted to `NT`) with ring
  operations only. `NT` is `CGAL::Interval_nt<false>` (under `CGAL::Protect_FPU_rounding`) or an
  exact number type such as `CGAL::Exact_rational`.
  */
  template <class NT>
  NT evaluate(const NT& x, const NT& y, const NT& z) const;

  /// @}
};
