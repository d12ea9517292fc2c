#include "jawsim/plugin/make_model/lineage_jaw_data.h"

#include <stdexcept>

namespace jawsim::plugin::make_model {
namespace {

// Transcribed from the ArtiSynth jaw lineage (Hannam et al. 2008; Sagl et al. 2019) as the data
// set amir-abdi/artisynth-rl (MIT, (c) 2018 Amir Abdi) gives it in model.yaml, in the converted
// model's frames (docs/fem-jaw-conversion.md): skull points in G, mandible points relative to the
// jaw origin (4.49293, -49.2765, -46.699) mm, hyoid points relative to the hyoid origin, mm.
// The right-side bite planes (_right) are the converter's mirrors of the lineage's left ones.
// Muscles: name, Fmax [N], lmax/lopt, tendon ratio, origin body, origin [mm], insertion body, insertion [mm].
const LineageMuscle kMuscles[] = {
    {"rat", 158, 1.269790839, 0.5, "skull", {-46.97013, -48.449439, 40.37318}, "mandible", {-40.309236, 21.34373, 19.537949}},
    {"lat", 158, 1.269790839, 0.5, "skull", {54.473563, -47.360126, 42.173689}, "mandible", {37.923014, 17.369068, 22.03508}},
    {"rmt", 95.6, 1.418629388, 0.48, "skull", {-66.586327, -0.485484, 46.193891}, "mandible", {-51.425941, 12.125968, 47.132727}},
    {"lmt", 95.6, 1.418629388, 0.48, "skull", {71.06237, -14.091587, 51.873681}, "mandible", {50.794257, 9.687821, 53.854891}},
    {"rpt", 75.6, 1.310854623, 0.51, "skull", {-67.111301, 29.19257, 26.608314}, "mandible", {-51.425941, 12.125968, 47.132727}},
    {"lpt", 75.6, 1.310854623, 0.51, "skull", {75.729553, 16.35228, 28.862392}, "mandible", {50.794257, 9.687821, 53.854891}},
    {"rsm", 190.4, 1.299650214, 0.46, "skull", {-50.709793, -49.038873, -13.978188}, "mandible", {-45.908507, 21.082901, -11.503054}},
    {"lsm", 190.4, 1.299650214, 0.46, "skull", {56.389613, -54.153328, -14.548243}, "mandible", {46.480937, 19.271372, -10.447406}},
    {"rdm", 81.6, 1.542827657, 0.29, "skull", {-58.412728, -27.167691, -5.91795}, "mandible", {-48.815112, 28.399911, 11.05402}},
    {"ldm", 81.6, 1.542827657, 0.29, "skull", {65.639951, -27.522186, -4.514685}, "mandible", {48.942218, 26.387636, 16.847403}},
    {"rmp", 174.8, 1.249814861, 0.64, "skull", {-18.367443, -27.470691, -20.187683}, "mandible", {-41.683731, 27.465588, -12.656034}},
    {"lmp", 174.8, 1.249814861, 0.64, "skull", {28.52599, -32.914032, -18.35427}, "mandible", {41.804853, 23.368853, -9.759747}},
    {"rsp", 28.671429, 1.36101083, 0, "skull", {-26.392279, -23.460137, -0.392087}, "mandible", {-48.67634, 40.407454, 40.20936}},
    {"lsp", 28.671429, 1.36101083, 0, "skull", {37.666092, -25.385023, 2.694259}, "mandible", {51.280132, 38.971137, 41.381442}},
    {"rip", 66.9, 1.317460317, 0, "mandible", {-48.912298, 40.672631, 36.765858}, "skull", {-18.243087, -29.030945, -8.613799}},
    {"lip", 66.9, 1.317460317, 0, "mandible", {49.934374, 38.366415, 38.160067}, "skull", {27.366066, -30.495081, -6.572023}},
    {"rad", 40, 1.284900285, 0, "hyoid", {-12.83892, -4.276504, 2.899015}, "mandible", {-14.006233, -25.883432, -31.677966}},
    {"lad", 40, 1.284900285, 0, "hyoid", {14.376892, -3.676921, 2.899016}, "mandible", {12.525339, -27.771347, -31.655938}},
    {"ram", 35.4, 1.284900285, 0, "mandible", {-16.067709, -16.611192, -21.00484}, "hyoid", {-2.22496, -12.876497, 1.07302}},
    {"lam", 35.4, 1.284900285, 0, "mandible", {16.617555, -17.108202, -21.753451}, "hyoid", {3.199134, -13.322859, 0.869108}},
    {"rpm", 35.4, 1.284900285, 0, "mandible", {-25.441875, 7.362242, -8.519651}, "hyoid", {-8.480425, -9.471004, 0.153346}},
    {"lpm", 35.4, 1.284900285, 0, "mandible", {25.431938, 4.891323, -7.861951}, "hyoid", {10.336943, -9.887317, 0.464932}},
    {"rgh", 32, 1.284900285, 0, "hyoid", {-2.631015, -8.518028, 3.160381}, "mandible", {-5.64512, -30.953966, -32.210809}},
    {"lgh", 32, 1.284900285, 0, "hyoid", {2.085691, -8.905775, 3.322056}, "mandible", {5.230079, -31.779202, -32.355544}},
};
// Muscle groups: name, members (muscles or earlier groups).
const LineageGroup kGroups[] = {
    {"lmy", "lam lpm"},
    {"rmy", "ram rpm"},
    {"bi_my", "lmy rmy"},
    {"llp", "lip lsp"},
    {"rlp", "rip rsp"},
    {"bi_lp", "llp rlp"},
    {"lt", "lat lmt lpt"},
    {"rt", "rat rmt rpt"},
    {"bi_t", "lt rt"},
    {"lm", "ldm lsm"},
    {"rm", "rdm rsm"},
    {"bi_m", "lm rm"},
    {"lhopen", "lad lmy lgh"},
    {"rhopen", "rad rmy rgh"},
    {"bi_hopen", "lhopen rhopen"},
    {"lpro", "llp"},
    {"rpro", "rlp"},
    {"bi_pro", "lpro rpro"},
    {"lopen", "lhopen lpro"},
    {"ropen", "rhopen rpro"},
    {"bi_open", "lopen ropen"},
    {"lclose", "lt lm lmp"},
    {"rclose", "rt rm rmp"},
    {"bi_close", "lclose rclose"},
    {"closers", "bi_close"},
    {"openers", "bi_open"},
};
// Markers: name, body, point [mm] in the body frame.
const LineagePoint kMarkers[] = {
    {"lower_incisor", "mandible", {-2.1160982, -44.925281, 6.397254}},
    {"c_r", "mandible", {11.78414, -40.028263, 6.164881}},
    {"m6_r", "mandible", {24.904182, -18.405213, 4.911614}},
    {"pm5_r", "mandible", {20.767833, -28.547513, 4.784871}},
    {"pm4_r", "mandible", {17.05059, -34.528796, 4.763759}},
    {"upper_incisor", "skull", {2.3768318, -94.201781, -40.301746}},
    {"jaw_ligament_l", "mandible", {52.827772, 37.917972, 39.613027}},
    {"jaw_ligament_r", "mandible", {-49.9944, 40.204392, 38.755645}},
    {"skull_ligament_r", "skull", {-44.941075, -2.024094, -0.831066}},
    {"skull_ligament_l", "skull", {55.33877, -3.137865, -0.504122}},
    {"lat_caps_l", "mandible", {62.010512, 38.702142, 38.663712}},
    {"med_caps_l", "mandible", {40.083312, 44.135062, 41.508687}},
    {"lat_caps_r", "mandible", {-61.072439, 42.816622, 37.651865}},
    {"med_caps_r", "mandible", {-39.887439, 47.141222, 38.415645}},
    {"rTmjOuterPosterior", "mandible", {-60.486419, 44.7052872, 36.33364}},
    {"rTmjOuterAnterior", "mandible", {-60.542666, 40.8452785, 36.374689}},
    {"rTmjInnerPosterior", "mandible", {-40.486419, 47.7052872, 37.33364}},
    {"rTmjInnerAnterior", "mandible", {-40.542666, 43.8452785, 37.374689}},
    {"rCapsulePosterior", "skull", {-47.049736, 1.4312215, -5.324311}},
    {"rCapsuleAnterior", "skull", {-48.569322, -18.338951, 1.7008584}},
    {"lTmjOuterPosterior", "mandible", {60.960602, 41.8566135, 39.7068977}},
    {"lTmjOuterAnterior", "mandible", {61.443659, 38.119529, 40.2188959}},
    {"lTmjInnerPosterior", "mandible", {39.44239, 45.8566135, 40.7068977}},
    {"lTmjInnerAnterior", "mandible", {40.443659, 42.119529, 41.2188959}},
    {"lCapsulePosterior", "skull", {56.613578, -1.363587, -4.6223223}},
    {"lCapsuleAnterior", "skull", {53.626018, -18.755689, 1.7161942}},
};
// Bite planes: name, point on the mandible [mm], plane point on the skull [mm], plane normal.
const LineageBitePlane kBitePlanes[] = {
    {"BiteICP", {-2.26103, -44.0217, 6.87158}, {2.2319, -93.2982, -39.82742}, {0, 0, -1}},
    {"Brux_M6", {24.9041, -18.4052, 4.9116}, {29.39703, -67.6817, -41.7874}, {-0.587785252, 0, -0.809016994}},
    {"Brux_C", {11.8622, -39.9166, 6.1264}, {16.35513, -89.1931, -40.5726}, {-0.739942112, 0.258819045, -0.620885153}},
    {"Brux_PM5", {20.7678, -28.5475, 4.78484}, {25.26073, -77.824, -41.91416}, {-0.64278761, 0, -0.766044443}},
    {"Brux_PM4", {17.0506, -34.5288, 4.7637}, {21.54353, -83.8053, -41.9353}, {-0.7193398, 0, -0.69465837}},
    {"Brux_M6_right", {-24.9041, -18.4052, 4.9116}, {-20.41117, -67.6817, -41.7874}, {0.587785252, 0, -0.809016994}},
    {"Brux_C_right", {-11.8622, -39.9166, 6.1264}, {-7.36927, -89.1931, -40.5726}, {0.739942112, 0.258819045, -0.620885153}},
    {"Brux_PM5_right", {-20.7678, -28.5475, 4.78484}, {-16.27487, -77.824, -41.91416}, {0.64278761, 0, -0.766044443}},
    {"Brux_PM4_right", {-17.0506, -34.5288, 4.7637}, {-12.55767, -83.8053, -41.9353}, {0.7193398, 0, -0.69465837}},
};
// Disk-ligament anchors and the anterior ligaments' wrap cylinders (mandible frame) [mm].
// Disk ligaments (model.yaml ligaments.list): bone markers, slack, and the anterior ligaments'
// wrap cylinders (ligaments.wrap_cylinders, on the mandible, radius 4 mm).
const LineageDiskLigament kDiskLigaments[] = {
    {"anterior_left", "left", "anterior", "mandible", {52.827772, 37.917972, 39.613027}, 4.0, true,
     {50.31907, 42.4058, 41.9905}, {0.964280963, -0.248668436, -0.0912482}, 4.0},
    {"anterior_right", "right", "anterior", "mandible", {-49.9944, 40.204392, 38.755645}, 4.0, true,
     {-49.88653, 44.18151, 39.94377}, {0.987781609, 0.103969227, 0.116094328}, 4.0},
    {"posterior_left", "left", "posterior", "skull", {55.33877, -3.137865, -0.504122}, 7.5, false, {}, {}, 0},
    {"posterior_right", "right", "posterior", "skull", {-44.941075, -2.024094, -0.831066}, 7.5, false, {}, {}, 0},
    {"lateral_left", "left", "lateral", "mandible", {62.010512, 38.702142, 38.663712}, 2.5, false, {}, {}, 0},
    {"lateral_right", "right", "lateral", "mandible", {-61.072439, 42.816622, 37.651865}, 2.5, false, {}, {}, 0},
    {"medial_left", "left", "medial", "mandible", {40.083312, 44.135062, 41.508687}, 1.9, false, {}, {}, 0},
    {"medial_right", "right", "medial", "mandible", {-39.887439, 47.141222, 38.415645}, 1.9, false, {}, {}, 0},
};

LineageJawData makeData() {
  LineageJawData data;
  data.muscles.assign(std::begin(kMuscles), std::end(kMuscles));
  data.groups.assign(std::begin(kGroups), std::end(kGroups));
  data.markers.assign(std::begin(kMarkers), std::end(kMarkers));
  data.bite_planes.assign(std::begin(kBitePlanes), std::end(kBitePlanes));
  data.disk_ligaments.assign(std::begin(kDiskLigaments), std::end(kDiskLigaments));
  // translate_frame.frame_origins_world: jaw and hyoid (the hyoid already shifted by (0, 7, -7)).
  data.jaw_origin_mm = Eigen::Vector3d(4.49293, -49.2765, -46.699);
  data.hyoid_origin_mm = Eigen::Vector3d(6.292288, -29.315105, -93.141151);
  // The condylar cartilages (cartilage_mandible_{left,right}.obj rotated into G): left x 44.57..66.54,
  // vertex centroid y -7.455, top z -0.49; right x -56.69..-35.09, y -4.931, top z -2.40.
  data.condyle_top_left_mm = Eigen::Vector3d(55.555, -7.455, -0.49);
  data.condyle_top_right_mm = Eigen::Vector3d(-45.89, -4.931, -2.40);
  data.mandible_mass_kg = 0.2;  // bodies[jaw].mass_kg
  // The converter's estimate (anterior body + two ramus plates, uniform density; docs/fem-jaw-conversion.md):
  // COM in the mandible frame, inertia about it [kg mm^2].
  data.mandible_com_mm = Eigen::Vector3d(-0.1800691284, -3.622426888, -2.377893309);
  data.mandible_inertia_kgmm2 << 214.2096747, 4.760205258, -8.404108181,  //
      4.760205258, 264.4534691, -83.64428262,                            //
      -8.404108181, -83.64428262, 318.2454959;
  data.gravity_m_per_s2 = Eigen::Vector3d(0, 0, -9.8);   // simulation.gravity -9800 mm/s^2
  data.jaw_linear_damping_Ns_per_m = 50;                  // bodies[jaw].frame_damping
  data.jaw_angular_damping_Nms_per_rad = 1e-4;            // rotary_damping 100 kg mm^2/s
  data.muscle_passive_fraction = 0.015;                   // muscles.passive_fraction
  data.capsule_stiffness_N_per_m = 2450;                  // constraints.condylar_capsule
  data.capsule_slack_mm = 7.5;
  data.disk_ligament_stiffness_N_per_m = 2.5e5;           // ligaments.material: 250 N/mm
  data.disk_ligament_damping_Ns_per_m = 50;
  return data;
}

}  // namespace

const LineageJawData& getLineageJawData() {
  static const LineageJawData data = makeData();
  return data;
}

const LineagePoint& findLineageMarker(const std::string& name) {
  for (const LineagePoint& marker : getLineageJawData().markers) {
    if (name == marker.name) return marker;
  }
  throw std::out_of_range("the lineage table has no marker '" + name + "'");
}

}  // namespace jawsim::plugin::make_model
