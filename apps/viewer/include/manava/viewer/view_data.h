// The data of the browser viewer: one JSON document ("view document") that the page renders.
// These functions only re-shape what the libraries computed (scene bodies, Mightability maps,
// navigation and guide runs) into arrays the page can draw; they hold no reasoning.
// Keys: docs/viewer.md.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "manava/navigation/grid_map.h"
#include "manava/navigation/rules.h"
#include "manava/navigation/simulator.h"
#include "manava/navigation/structure.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/world/scene.h"

namespace manava::viewer {

/// scene: {name, workspace, entities, agents} (world::sceneToJson) plus
/// bodies[]: {entity, kind, link, shape: {type, size | radius,height | radius | mesh}, p: [x,y,z], q: [x,y,z,w]}
/// and meshes[]: {vertices: [x,y,z,...], triangles: [a,b,c,...]} (each mesh once).
nlohmann::json sceneView(const world::Scene& scene);

/// perspective: perspective::perspectiveJson (efforts, actions, occluders, obstructors, timing) plus
/// grid: {min, cell, dims}, support_cells[], open_side_cells[] (cell indices) and per agent
/// clouds: {see: {cells[], level[]}, reach: {<side>: {cells[], level[]}}}: every cell of the
/// Whole_Body map with the lowest effort level (0..3) whose cumulative map holds it.
nlohmann::json perspectiveView(const perspective::PerspectiveEngine& engine);

/// map: {width, height, resolution, origin: [x, y], cells: "012…" (free / occupied / unknown, row 0
/// first = lowest y), voronoi: [cell indices], ibls: [{p1, p2, kind}]}.
nlohmann::json mapView(const navigation::OccupancyGrid& map, const navigation::Structure& structure);
/// run: {label, kind, success, map: <key into the document's maps{}>, robot: [[t, x, y, heading, active], ...],
/// people: [{id, radius, samples: [[t, x, y, heading, active], ...]}], events[], path: [[x, y]]}.
nlohmann::json runView(const std::string& label, const std::string& kind, const navigation::SimResult& sim,
                       const std::string& map_key);

/// regions: {intimate, personal, social: {front, back, left, right}} in metres, person frame (x
/// along the heading): the proximity regions the page draws around each person.
nlohmann::json regionsView(const navigation::ProximityParams& proximity);

/// The run view of a saved run: the JSON of `manava navigate --json` (path[], people[], events[],
/// metrics) or of `manava guide --json` (robot[], person_trajectory[], states[], events[], route,
/// metrics), re-shaped as runView() does. @throws InputError naming `source` when it is neither.
nlohmann::json runViewFromJson(const nlohmann::json& run, const std::string& source, const std::string& map_key);

/// plan_view: the robot posed along each trajectory of a manipulation plan (`manava plan --json`):
/// {trajectories: [{name, agent, times: [s], frames: [[{entity, link, p, q}, ...] per waypoint]}],
/// skipped: [{name, reason}]}. Reads trajectories[] with `agent` (or `robot`), `joint_names` (or
/// `joints`) and `waypoints` (or `points`) of {`t` (or `time`), `q` (or `positions`)}; poses through
/// the world's forward kinematics (Scene::setAgentJoint). Leaves `scene` at the last waypoint.
nlohmann::json planView(world::Scene& scene, const nlohmann::json& plan);

/// Reads an optional JSON input (facts, affordances, plan, run). @throws InputError naming the file
/// and the parser's position when it is not JSON.
nlohmann::json readJsonFile(const std::filesystem::path& file);

}  // namespace manava::viewer
