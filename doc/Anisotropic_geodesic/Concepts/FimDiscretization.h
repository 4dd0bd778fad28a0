/*!
\ingroup PkgAnisotropicGeodesicConcepts
\cgalConcept

The concept `FimDiscretization` describes the nodes on which
`CGAL::Anisotropic_geodesic::Fast_iterative_method` solves: their indices, their coordinates,
their grouping into blocks, the location of point sources and the interpolation of a
distance field.

Nodes are identified by *slots*, integers below `number_of_slots()`; a slot may be a hole (not a
node), so that a narrow band or a sparse subset of a grid keeps the indexing of its blocks.
Block `b` owns the slots `[b * block_size, (b + 1) * block_size)`: the solver processes the nodes
block by block, a block being the unit of work of its threads.

The neighbours of a node are not part of this concept: they are given by the local update (a
model of `FimLocalUpdate`) through its stencil.

\cgalHasModel `CGAL::Anisotropic_geodesic::Regular_grid<Traits, D>` (and its aliases
`CGAL::Anisotropic_geodesic::Regular_grid_2` and `CGAL::Anisotropic_geodesic::Regular_grid_3`)
\cgalHasModel `CGAL::Anisotropic_geodesic::Triangle_mesh_domain<TriangleMesh, Traits, VertexPointMap>`

\sa `FimLocalUpdate`
\sa `TensorField`
*/
class FimDiscretization
{
public:
  /// \name Types
  /// @{

  /*!
  The number type.
  */
  typedef unspecified_type FT;

  /*!
  The index of a slot: an unsigned integer type.
  */
  typedef unspecified_type Node_index;

  /*!
  The coordinates of a point of the domain: `Eigen::Matrix<FT, D, 1>`, `D` being the dimension
  of the domain.
  */
  typedef unspecified_type Coordinates;

  /// @}

  /// \name Constants
  /// @{

  /*!
  The index that stands for "no node".
  */
  static const Node_index null_node;

  /*!
  The number of slots per block.
  */
  static const std::size_t block_size;

  /*!
  The number of passes over a block per visit that `Fast_iterative_method` makes when
  `Fim_options::max_block_sweeps` is left at its default (negative) and the solve uses a front
  window (`Fim_options::front_width` finite, one label slot). Optional: without it, and without a
  window, the solver makes one pass. `Regular_grid` sets 2 in 2D (measured to halve the
  iterations) and 1 in 3D; `Triangle_mesh_domain` does not set it.
  */
  static constexpr int default_block_sweeps = unspecified_value;

  /// @}

  /// \name Nodes and Blocks
  /// @{

  /*!
  The number of nodes (slots that are nodes).
  */
  std::size_t number_of_nodes() const;

  /*!
  The number of slots: every node index is below it; a multiple of `block_size`.
  */
  std::size_t number_of_slots() const;

  /*!
  The number of blocks, `number_of_slots() / block_size`.
  */
  std::size_t number_of_blocks() const;

  /*!
  Whether slot `n` is a node (`false` for `null_node` and for holes).
  */
  bool is_node(Node_index n) const;

  /*!
  The block that owns slot `n`, that is `n / block_size`.
  */
  static std::size_t block_of(Node_index n);

  /*!
  The coordinates of node `n`.
  */
  Coordinates coordinates(Node_index n) const;

  /// @}

  /// \name Sources and Interpolation
  /// @{

  /*!
  Whether the point `p` lies in the domain. Points with a coordinate that is not a number are
  outside.
  */
  bool contains(const Coordinates& p) const;

  /*!
  Calls `f(n, d)` once for every node `n` near `p`, with `d` the displacement from `p` to the
  node (on periodic domains, the shortest one): the corners of the cell that contains `p`, and
  every node within Euclidean distance `radius` of `p`. The solver initialises these nodes of
  a point source with the exact distance of the metric frozen at the source.

  \tparam F a functor with an operator `void(Node_index, const Coordinates&)`
  \pre `contains(p)`
  */
  template <class F>
  void for_each_node_near(const Coordinates& p, FT radius, F f) const;

  /*!
  The interpolation stencil at `p`: writes at most 16 nodes to `nodes` (`null_node` where
  a node is missing), their interpolation weights to `weights` and the gradients of the weights
  with respect to `p` to `gradients`, and returns their number; returns 0 if `p` is outside the
  domain. `CGAL::Anisotropic_geodesic::Distance_field::interpolate()` uses it for the value and
  the gradient of a distance field.
  */
  int interpolation_stencil(const Coordinates& p, Node_index* nodes, FT* weights,
                            Coordinates* gradients) const;

  /// @}
};
