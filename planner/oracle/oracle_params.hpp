#pragma once
// Parameters of the oracle's search (planner/oracle/oracle_search.hpp): the motion primitives,
// the discretisation of its duplicate detection, the margin it keeps and its budget. Read from
// the scenario's `planner: {oracle: {...}}` block through for_each_param().

#include "planner/param_info.hpp"

namespace ramp::planner {

struct OracleParams {
  double primitive_time{0.5};  ///< each primitive holds its (v, w) targets this long: the search decides at multiples of it [s]
  int speed_levels{3};         ///< target speeds of the primitives: 0, v_max / (n - 1), ..., v_max (forward only)
  int turn_levels{5};          ///< target turn rates: -w_max .. w_max in n evenly spaced levels (odd n includes 0)
  double cell{0.1};            ///< duplicate detection: bin of the position across the heading [m]
  double along_cell{0.05};     ///< duplicate detection: bin of the position along the heading (how far a state has come decides what it can pass in time) [m]
  int heading_bins{24};        ///< duplicate detection: bins of the heading over a full turn
  double margin{0.01};         ///< footprints (and the world's edge) closer than this count as touching: room for tracking error [m]
  int max_expansions{1000000}; ///< budget: nodes expanded before the search gives up (status `budget`)
  double grid_cell{0.05};      ///< cell of the grid of distances around what never moves (heuristic, reachability) [m]
  double tail_time{1.0};       ///< after the goal, the last primitive is continued this long (a reference for the tracker) [s]
};

/// Calls f(info, field) for every key of the `oracle:` block; field is int& or double&.
template <class F>
void for_each_param(OracleParams& p, F&& f) {
  f(ParamInfo{"primitive_time", "s", "each motion primitive holds its speed and turn-rate targets this long", 0.01, 10},
    p.primitive_time);
  f(ParamInfo{"speed_levels", "", "target speeds of the primitives: 0 .. v_max in this many levels", 2, 9},
    p.speed_levels);
  f(ParamInfo{"turn_levels", "", "target turn rates of the primitives: -w_max .. w_max in this many levels", 1, 15},
    p.turn_levels);
  f(ParamInfo{"cell", "m", "duplicate detection: bin of the position across the heading", 1e-3, 10}, p.cell);
  f(ParamInfo{"along_cell", "m", "duplicate detection: bin of the position along the heading", 1e-3, 10},
    p.along_cell);
  f(ParamInfo{"heading_bins", "", "duplicate detection: bins of the heading over a full turn", 1, 720},
    p.heading_bins);
  f(ParamInfo{"margin", "m", "footprints and the world's edge closer than this count as touching", 0, 1}, p.margin);
  f(ParamInfo{"max_expansions", "", "nodes expanded before the search gives up (status budget)", 1, 1e8},
    p.max_expansions);
  f(ParamInfo{"grid_cell", "m", "cell of the grid of distances around obstacles that never move", 1e-3, 10},
    p.grid_cell);
  f(ParamInfo{"tail_time", "s", "after the goal, the last primitive continues this long for the tracker", 0, 60},
    p.tail_time);
}

}  // namespace ramp::planner
