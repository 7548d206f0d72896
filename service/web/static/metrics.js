// Headings for the study's metrics, keyed as the API names them (unit in the key).
const kLabels = {
  final_lateral_m: "final lateral Y (m)",
  max_lateral_m: "largest |Y| (m)",
  max_abs_force_Y_N: "peak lateral force (N)",
  mean_attack_angle_deg: "attack angle (°)",
  mean_edge_angle_deg: "edge angle (°)",
  sink_m: "sink (m)",
  turn_radius_m: "turn radius (m)",
};

export function metric_label(key) { return kLabels[key] ?? key.replaceAll("_", " "); }
