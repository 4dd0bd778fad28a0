/*!
\ingroup PkgAnisotropicGeodesicConcepts
\cgalConcept

The concept `TensorField` describes the metric `M` of the equation
\f$ \sqrt{\nabla g^T M \nabla g} = 1 \f$: a symmetric positive definite `D` x `D` tensor at each
node of a discretization, expressed in the discretization's coordinates (for a parametric
surface, the parameter-domain tensor \f$ M_{uv} \f$).

The local update evaluates the field once per node, before the solver iterates, and checks
every value: a tensor that is not finite or not symmetric positive definite makes the solver's
constructor throw `CGAL::Anisotropic_geodesic::Invalid_input`, naming the node.

\cgalHasModel `CGAL::Anisotropic_geodesic::Constant_tensor_field<Traits, D>`,
`CGAL::Anisotropic_geodesic::Tensor_field_from_functor<Traits, D, F>`,
`CGAL::Anisotropic_geodesic::Isotropic_surface_metric<Surface>`,
`CGAL::Anisotropic_geodesic::Curvature_tensor_metric<Surface>`,
`CGAL::Anisotropic_geodesic::Isotropic_mesh_metric<Traits>`,
`CGAL::Anisotropic_geodesic::Mesh_curvature_tensor_metric<Domain>`,
`CGAL::Anisotropic_geodesic::Mesh_vertex_tensor_metric<Domain, VertexTensorMap>`,
`CGAL::Anisotropic_geodesic::Difference_curvature_tensor_metric<Surface, Grid>`,
`CGAL::Anisotropic_geodesic::Tangent_tensor_field<Surface, F>`

\sa `FimDiscretization`
\sa `FimLocalUpdate`
*/
class TensorField
{
public:
  /// \name Types
  /// @{

  /*!
  The number type, the `FT` of the traits class.
  */
  typedef unspecified_type FT;

  /*!
  The tensor type, `Eigen::Matrix<FT, D, D>`.
  */
  typedef unspecified_type Matrix;

  /*!
  The coordinate type, `Eigen::Matrix<FT, D, 1>`: the discretization's `Coordinates`.
  */
  typedef unspecified_type Coordinates;

  /// @}

  /// \name Constants
  /// @{

  /*!
  `true` if the field takes the same value everywhere: the local update then evaluates it once
  (at the first node) and precomputes the geometry of its simplices. Optional: a field without
  this member is treated as varying.
  */
  static constexpr bool is_constant = unspecified_value;

  /*!
  The `Fim_options::front_width` that `Fast_iterative_method` uses for this field when the
  option is left at its default (negative). Optional: without it the default is infinity (the
  plain method). The parametric surfaces' metrics set 1, measured to halve the updates per node.
  */
  static constexpr double default_front_width = unspecified_value;

  /// @}

  /// \name Operations
  /// @{

  /*!
  Returns the tensor at node `n` of coordinates `x` (a type convertible to `Matrix`).
  `Node_index` is the node index type of the discretization.
  */
  template <class Node_index>
  Matrix operator()(Node_index n, const Coordinates& x) const;

  /*!
  The Gaussian curvature at node `n` of coordinates `x`. Optional: with it
  `Shape_cluster_segmentation::segment()` without a key takes the seeds in increasing `|K|`, the
  paper's order for the curvature metric (section 5.1); `Curvature_tensor_metric` and
  `Mesh_curvature_tensor_metric` have it.
  */
  template <class Node_index>
  FT gaussian_curvature(Node_index n, const Coordinates& x) const;

  /// @}
};
