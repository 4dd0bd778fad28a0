/*!
\ingroup PkgAnisotropicGeodesicConcepts
\cgalConcept

The concept `ImplicitSurfaceOracle_3` describes a surface given implicitly as the iso-surface
\f$ f(x) = c \f$ of a twice differentiable function \f$ f : \mathbb{R}^3 \to \mathbb{R} \f$:
the value, the gradient and the Hessian of `f` at any point of a bounding box, the iso-value `c`
and the box.

Convention (method notes, section 3): \f$ F = f - c \f$ is *positive inside* the surface, so the
outward unit normal is \f$ n = -\nabla F / |\nabla F| \f$, Kindlmann's geometry tensor is
\f$ G = -P H P / |\nabla F| \f$ with \f$ P = I - n n^T \f$, and a sphere of radius `R` has both
principal curvatures \f$ +1/R \f$. Curvatures depend only on the level sets of `f`, not on its
scaling; `f` need not be a distance function.

\cgalHasModel `CGAL::Anisotropic_geodesic::Implicit_sphere<Traits>`,
`CGAL::Anisotropic_geodesic::Implicit_torus<Traits>`,
`CGAL::Anisotropic_geodesic::Implicit_ellipsoid<Traits>`,
`CGAL::Anisotropic_geodesic::Implicit_surface_from_functor<Traits, F>`

\sa `ImplicitSurfaceOracleWithExactSign_3`
\sa `CGAL::Anisotropic_geodesic::compute_implicit_geometry()`
*/
class ImplicitSurfaceOracle_3
{
public:
  /// \name Types
  /// @{

  /*!
  The traits class, a model of `AnisotropicGeodesicTraits`.
  */
  typedef unspecified_type Traits;

  /*!
  The number type, `Traits::FT`.
  */
  typedef unspecified_type FT;

  /*!
  A point or vector of \f$ \mathbb{R}^3 \f$: `Eigen::Matrix<FT, 3, 1>`.
  */
  typedef unspecified_type Vector;

  /*!
  A 3 x 3 matrix: `Eigen::Matrix<FT, 3, 3>`.
  */
  typedef unspecified_type Matrix;

  /// @}

  /// \name Operations
  /// @{

  /*!
  The value `f(x)` (not `f(x) - iso_value()`).
  \pre `x` lies in `bounding_box()`.
  */
  FT value(const Vector& x) const;

  /*!
  Writes `f(x)`, the gradient of `f` at `x` and its (symmetric) Hessian at `x` to `f`,
  `gradient` and `hessian`. The derivatives are those of `f` itself (exact for the analytic
  models, exact for the reconstruction of a volume image).
  \pre `x` lies in `bounding_box()`.
  */
  void derivatives(const Vector& x, FT& f, Vector& gradient, Matrix& hessian) const;

  /*!
  Optional: writes `f(x)` and the gradient of `f` at `x`, the same values as `derivatives()`.
  Where only these are needed (the band rule of `make_implicit_band()` at every node of the
  candidate bricks) a model that has it is called instead of `derivatives()`, to save the
  Hessian. `Bspline_volume_oracle` has it.
  \pre `x` lies in `bounding_box()`.
  */
  void value_and_gradient(const Vector& x, FT& f, Vector& gradient) const;

  /*!
  Optional: the values and gradients at the nodes `(xs[i], ys[j], zs[k])` of a tensor-product
  lattice, `i < nx <= 8`, `j < ny <= 8`, `k < nz <= 8`, written to `f[i + 8 (j + 8 k)]` and
  `gradient[i + 8 (j + 8 k)]`, the same values as `value_and_gradient()` (or `derivatives()`) at
  each node. A model that has it is called once per brick of \f$ 8^3 \f$ nodes by
  `make_implicit_band()`, where the nodes can share work (for a spline, its coefficients).
  `Bspline_volume_oracle` has it.
  \pre the nodes lie in `bounding_box()`.
  */
  void values_and_gradients_on_lattice(const FT* xs, int nx, const FT* ys, int ny, const FT* zs, int nz, FT* f,
                                       Vector* gradient) const;

  /*!
  The iso-value `c`: the surface is \f$ f = c \f$ and \f$ f - c > 0 \f$ inside.
  */
  FT iso_value() const;

  /*!
  The box in which the oracle may be evaluated and which contains the surface: its minimum
  and maximum corners. The narrow band is built over this box.
  */
  std::pair<Vector, Vector> bounding_box() const;

  /// @}
};
