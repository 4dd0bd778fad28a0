// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_INTERNAL_OPTIONAL_MEMBERS_H
#define CGAL_ANISOTROPIC_GEODESIC_INTERNAL_OPTIONAL_MEMBERS_H

// The optional members of the package's concepts, detected in one place: each is an alias
// template naming the member's expression, and `has_member<Member, T...>` says whether it is
// well-formed for the given types. The concept pages list these members as optional.

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

template <class, template <class...> class Member, class... T>
struct Member_detector : std::false_type {};
template <template <class...> class Member, class... T>
struct Member_detector<std::void_t<Member<T...>>, Member, T...> : std::true_type {};

// Whether `Member<T...>` is well-formed.
template <template <class...> class Member, class... T>
constexpr bool has_member = Member_detector<void, Member, T...>::value;

namespace optional_member {

// TensorField: `static constexpr bool is_constant = true` (the same tensor at every node).
template <class F>
using is_constant = std::enable_if_t<F::is_constant>;
// TensorField: `default_front_width`, the solver's front window for this metric.
template <class F>
using default_front_width = decltype(F::default_front_width);
// TensorField (difference-curvature metrics): `eigenvalues(n)`, the default seed key g1 g2.
template <class F, class Node_index>
using eigenvalues = decltype(std::declval<const F&>().eigenvalues(std::declval<Node_index>()));
// TensorField (curvature metrics MC): `gaussian_curvature(n, x)`, the default seed key |K|.
template <class F, class Node_index, class Coordinates>
using gaussian_curvature =
    decltype(std::declval<const F&>().gaussian_curvature(std::declval<Node_index>(), std::declval<Coordinates>()));

// FimDiscretization: `default_block_sweeps`, the passes over a block per iteration.
template <class G>
using default_block_sweeps = decltype(G::default_block_sweeps);
// A node predicate of `Regular_grid`: `may_keep_brick(brick)`, answering for a whole brick.
template <class K, class Grid_index>
using may_keep_brick = decltype(std::declval<const K&>().may_keep_brick(std::declval<const Grid_index&>()));

// FimLocalUpdate: adaptive stencils list the nodes that read a node (`lists_dependents()`,
// `for_each_dependent()`), and a second-order mode (`second_order_update()`).
template <class U>
using lists_dependents = decltype(std::declval<const U&>().lists_dependents());
template <class U>
using second_order_update = decltype(std::declval<const U&>().second_order_update());

// ParametricSurface_3: `has_poles(axis)`.
template <class S>
using has_poles = decltype(std::declval<const S&>().has_poles(0));

// ImplicitSurfaceOracle_3: bounds of f and |grad f| over a box, the value and gradient without
// the Hessian, and tensor-product lattices of values and gradients at once.
template <class O>
using bounds_on_box = decltype(std::declval<const O&>().bounds_on_box(
    std::declval<const typename O::Vector&>(), std::declval<const typename O::Vector&>(),
    std::declval<typename O::FT&>(), std::declval<typename O::FT&>(), std::declval<typename O::FT&>()));
template <class O>
using value_and_gradient = decltype(std::declval<const O&>().value_and_gradient(
    std::declval<const typename O::Vector&>(), std::declval<typename O::FT&>(), std::declval<typename O::Vector&>()));
template <class O>
using values_and_gradients_on_lattice = decltype(std::declval<const O&>().values_and_gradients_on_lattice(
    std::declval<const typename O::FT*>(), 0, std::declval<const typename O::FT*>(), 0,
    std::declval<const typename O::FT*>(), 0, std::declval<typename O::FT*>(), std::declval<typename O::Vector*>()));

// The functor of `Implicit_surface_from_functor`: `void derivatives(x, f, g, H)`.
template <class F, class FT, class V, class M>
using derivatives = std::enable_if_t<std::is_void<decltype(std::declval<const F&>().derivatives(
    std::declval<const V&>(), std::declval<FT&>(), std::declval<V&>(), std::declval<M&>()))>::value>;

} // namespace optional_member

// Whether a tensor field declares itself constant (`is_constant = true`).
template <class F>
constexpr bool is_constant_tensor_field = has_member<optional_member::is_constant, F>;

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_INTERNAL_OPTIONAL_MEMBERS_H
