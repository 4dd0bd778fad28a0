/*!
\ingroup PkgAnisotropicGeodesicConcepts
\cgalConcept

The concept `FimLocalUpdate` describes the local solver of
`CGAL::Anisotropic_geodesic::Fast_iterative_method`: for a node, the neighbours it reads (the
vertices of its stencil) and its new value computed from theirs, for one tensor field on one
discretization.

The stencil must be symmetric: the vertices of a node are also the nodes whose update reads it,
so that the solver can find the dependents of a changed node with `gather()` and
`reverse_index()`. The update must be monotone (a lower neighbour value never gives a higher
result) and never return more than the current value `best`; then the solver converges to the
unique fixed point of the scheme whatever the order of the updates and the number of threads.

\cgalHasModel `CGAL::Anisotropic_geodesic::Hopf_lax_update<Regular_grid<Traits, D>, TensorField>`
(the Hopf-Lax update over the simplices of a `CGAL::Anisotropic_geodesic::Grid_stencil`)
\cgalHasModel `CGAL::Anisotropic_geodesic::Hopf_lax_update<Triangle_mesh_domain<TriangleMesh, Traits, VertexPointMap>, TensorField>`
(the Hopf-Lax update over the 1-ring triangles of a mesh vertex)

\sa `FimDiscretization`
\sa `TensorField`
*/
class FimLocalUpdate
{
public:
  /// \name Types
  /// @{

  /*!
  The discretization, a model of `FimDiscretization`.
  */
  typedef unspecified_type Discretization;

  /*!
  The number type, `Discretization::FT`.
  */
  typedef unspecified_type FT;

  /*!
  The node index, `Discretization::Node_index`.
  */
  typedef unspecified_type Node_index;

  /*!
  The coordinates, `Discretization::Coordinates`.
  */
  typedef unspecified_type Coordinates;

  /*!
  The stencil: which neighbours a node reads, and how they form simplices (for the model,
  `CGAL::Anisotropic_geodesic::Grid_stencil<D>`).
  */
  typedef unspecified_type Stencil;

  /// @}

  /// \name Constants
  /// @{

  /*!
  An upper bound of the number of stencil vertices, at most 32 (the solver keeps one bit per
  vertex in a 32-bit mask).
  */
  static constexpr int max_vertices = unspecified_value;

  /// @}

  /// \name Creation
  /// @{

  /*!
  The stencil used when none is given.
  */
  static Stencil default_stencil();

  /*!
  Prepares the update of the discretization `d` for the tensor field `m` (a model of
  `TensorField`) with the stencil `s`: evaluates and checks the tensors.
  \throws CGAL::Anisotropic_geodesic::Invalid_input if a tensor is not finite or not symmetric
  positive definite, or if the stencil is not acceptable.
  */
  FimLocalUpdate(const Discretization& d, const TensorField& m, const Stencil& s = default_stencil());

  /*!
  Optional: the same with the solver's concurrency tag (`CGAL::Sequential_tag` or
  `CGAL::Parallel_tag`), with which the tensors may be prepared by several threads. The solver
  uses this constructor when the model has it, and the three-argument one otherwise.
  */
  template <class ConcurrencyTag>
  FimLocalUpdate(const Discretization& d, const TensorField& m, const Stencil& s, ConcurrencyTag tag);

  /// @}

  /// \name Operations
  /// @{

  /*!
  Writes to `out` the nodes at the stencil vertices of node `n` (`Discretization::null_node`
  where there is none) and returns their number, at most `max_vertices`. The order of the
  vertices is the same for every node.
  */
  int gather(Node_index n, Node_index* out) const;

  /*!
  For `ids` written by `gather(n, ids)`: the position of `n` among the stencil vertices of
  node `ids[i]` (it may depend on `n`: on a mesh the rings differ from vertex to vertex, and on
  a grid with poles a move across a pole comes back mirrored).
  */
  int reverse_index(Node_index n, int i) const;

  /*!
  The new value of node `n` from the values `v` at its stencil vertices (in the order of
  `gather()`, `+infinity` where there is no value): the minimum of `best` and of every
  candidate of the local solver. Only the candidates that use a vertex whose bit is set in
  `changed` (bit `i` for vertex `i`) need to be evaluated: the others were taken into account
  when `best` was computed.
  */
  FT evaluate(Node_index n, const FT* v, FT best, std::uint32_t changed) const;

  /*!
  Whether the update of node `m` can be lowered by a new value of its stencil vertex `j` that is
  not below the value of `m` (through a non-causal simplex). The solver asks it with
  `m = ids[i]` and `j = reverse_index(n, i)` for `ids` written by `gather(n, ids)`;
  if `false`, it does not revisit `m` in that case.
  */
  bool may_depend_downwind(Node_index m, int j) const;

  /*!
  The cost of the straight displacement `d` from node `n` in the metric frozen at `n`,
  \f$ \sqrt{d^T M(n)^{-1} d} \f$: the exact distance for a tensor that is constant near `n`.
  The solver uses it to initialise the nodes around a point source.
  */
  FT distance(Node_index n, const Coordinates& d) const;

  /*!
  An upper bound, over all nodes, of the cost of one stencil step: how far above a node's value
  the values it depends on through non-causal simplices can lie. With a stop distance the
  solver keeps the nodes up to that much beyond it, so that the values below the stop distance
  are those of the unbounded solve.
  */
  double max_step_cost() const;

  /// @}
};
