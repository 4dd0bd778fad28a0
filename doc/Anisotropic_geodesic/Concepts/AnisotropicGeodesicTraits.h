/*!
\ingroup PkgAnisotropicGeodesicConcepts
\cgalConcept

The concept `AnisotropicGeodesicTraits` describes the geometric and numerical types that the
classes of the package take from their `Traits` template parameter: the number type and the
point and vector types of a %CGAL kernel, plus fixed-size dense matrices and vectors for the
metric tensors.

The discretizations (`CGAL::Anisotropic_geodesic::Regular_grid`), the tensor fields
(`CGAL::Anisotropic_geodesic::Constant_tensor_field`,
`CGAL::Anisotropic_geodesic::Tensor_field_from_functor`) and the local update use the number
type `FT`; their coordinates and tensors are Eigen matrices of `FT`.

\cgalHasModel `CGAL::Anisotropic_geodesic::Anisotropic_geodesic_traits<K>`, for any %CGAL kernel `K`
*/
class AnisotropicGeodesicTraits
{
public:
  /// \name Types
  /// @{

  /*!
  The number type: a model of `FieldWithSqrt` and `RealEmbeddable` (the solver compares values,
  takes square roots and converts to `double` for error messages).
  */
  typedef unspecified_type FT;

  /*!
  The 2D point type of the kernel.
  */
  typedef unspecified_type Point_2;

  /*!
  The 3D point type of the kernel.
  */
  typedef unspecified_type Point_3;

  /*!
  The 3D vector type of the kernel.
  */
  typedef unspecified_type Vector_3;

  /*!
  A `D` x `D` matrix of `FT` (`Eigen::Matrix<FT, D, D>` in the model), for `D` = 2 or 3:
  the type of the metric tensors.
  */
  template <int D>
  using Matrix = unspecified_type;

  /*!
  A column vector of `D` coordinates of `FT` (`Eigen::Matrix<FT, D, 1>` in the model).
  */
  template <int D>
  using Vector = unspecified_type;

  /// @}
};
