/*!
\ingroup PkgAnisotropicGeodesicConcepts
\cgalConcept

The concept `ParametricSurface_3` describes a smooth parametric surface `S(u, v)` of 3D space over
a parameter rectangle `[u_min, u_max] x [v_min, v_max]`, each axis possibly periodic, through its
exact second-order jet: the curvature metrics are computed from exact derivatives, never from
finite differences on the sample grid (method notes, section 1).

The orientation of the surface is that of `S_u x S_v`; the principal curvatures are the
eigenvalues of `W = G^-1 B` with `B_ij = -<S_ij, n>` (a sphere with outward normal has `k = +1/R`).

\cgalHasModelsBegin
\cgalHasModels{CGAL::Anisotropic_geodesic::Plane_patch<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Sphere<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Torus<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Cylinder<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Ellipsoid<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Hyperbolic_paraboloid<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Monkey_saddle<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Compound_cylinder<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Face_like_surface<Traits>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Height_field_surface<Traits, HeightFunction>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Parametric_surface_from_point_map<Traits, PointMap>}
\cgalHasModels{CGAL::Anisotropic_geodesic::Bspline_surface<Traits>}
\cgalHasModelsEnd

\sa `CGAL::Anisotropic_geodesic::compute_parametric_geometry()`
\sa `CGAL::Anisotropic_geodesic::Curvature_tensor_metric<Surface>`
*/
class ParametricSurface_3
{
public:
  /// \name Types
  /// @{

  /*!
  A model of `AnisotropicGeodesicTraits`.
  */
  typedef unspecified_type Traits;

  /*!
  The number type, `Traits::FT`.
  */
  typedef unspecified_type FT;

  /*!
  The 3D point type, `Traits::Point_3`.
  */
  typedef unspecified_type Point_3;

  /*!
  The jet type, `CGAL::Anisotropic_geodesic::Parametric_surface_jet<Traits>`.
  */
  typedef unspecified_type Jet;

  /// @}

  /// \name Parameter domain
  /// @{

  /*!
  The lower end of the parameter interval of `u`.
  */
  FT u_min() const;

  /*!
  The upper end of the parameter interval of `u` (excluded when `u` is periodic).
  */
  FT u_max() const;

  /*!
  The lower end of the parameter interval of `v`.
  */
  FT v_min() const;

  /*!
  The upper end of the parameter interval of `v` (excluded when `v` is periodic).
  */
  FT v_max() const;

  /*!
  The lower end of the parameter interval of `axis` (0 for `u`, 1 for `v`).
  */
  FT parameter_min(int axis) const;

  /*!
  The upper end of the parameter interval of `axis` (0 for `u`, 1 for `v`).
  */
  FT parameter_max(int axis) const;

  /*!
  The length of the parameter interval of `axis`: the period when `is_periodic(axis)`.
  */
  FT period(int axis) const;

  /*!
  `true` if `S` is periodic along `axis` (0 for `u`, 1 for `v`) with period `period(axis)`:
  a grid on it has nodes `u_min + i period / N`, without a duplicated seam node.
  */
  bool is_periodic(int axis) const;

  /*!
  `true` if both ends of `axis` are poles, where the surface degenerates to a point and `G` is
  singular (the polar angle of a sphere). Optional: a model without it has no poles.
  `CGAL::Anisotropic_geodesic::make_parameter_grid()` staggers the grid away from poles.
  */
  bool has_poles(int axis) const;

  /// @}

  /// \name Evaluation
  /// @{

  /*!
  The jet `S, S_u, S_v, S_uu, S_uv, S_vv` at `(u, v)`, exact up to the rounding of the evaluation.
  Along a periodic axis any value is accepted.
  */
  Jet jet(const FT& u, const FT& v) const;

  /*!
  The point `S(u, v)`.
  */
  Point_3 point(const FT& u, const FT& v) const;

  /// @}
};
