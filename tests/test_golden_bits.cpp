// Golden bits: whole episodes through the public path (the fitness oracle and
// ubot::runEpisodes), their results pinned exactly. A refactor must leave
// every value below bit for bit the same; a change of bits (a new law, a
// different operation order, other compiler flags) must be seen and explained
// in the commit that makes it, together with the new values.
//
// The values belong to one build configuration (recorded with GCC 12,
// -ffp-contract=off, 8 lanes, with and without -march=native on an AVX-512
// machine; docs/engine.md, "Determinism"): on another one the test reports
// the values it got. The float cases pin the float lanes (16 per block,
// recorded with -march=native on AVX-512). UBOT_PRINT_GOLDEN=1 prints every case's
// values as C++ literals (shortest round-trip decimals), to paste below.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "test_models.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/fitness_oracle.hpp"

using namespace testing_models;

namespace {

std::string literal(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Compares bit for bit, reporting every difference; prints the literals on
// request.
void expectGolden(const std::string& name, const std::vector<double>& got, const std::vector<double>& want) {
  if (std::getenv("UBOT_PRINT_GOLDEN")) {
    std::string out = "  // " + name + "\n  {";
    for (std::size_t k = 0; k < got.size(); ++k) out += (k % 4 ? " " : "\n   ") + literal(got[k]) + ",";
    std::printf("%s\n  },\n", out.c_str());
  }
  ASSERT_EQ(got.size(), want.size()) << name;
  int differ = 0;
  for (std::size_t k = 0; k < got.size(); ++k)
    if (!sameBits(got[k], want[k]) && differ++ < 8)
      ADD_FAILURE() << name << " value " << k << ": got " << literal(got[k]) << ", golden " << literal(want[k]);
  EXPECT_EQ(differ, 0) << name << ": " << differ << " of " << got.size() << " values differ";
}

const ubot::ModuleDescription& desc() {
  static const ubot::ModuleDescription d = moduleDescription();
  return d;
}

// Every lane's distance, COG samples and mean contact count.
std::vector<double> oracleValues(const std::string& robot, ubot::ControllerType c, const std::vector<double>& genes,
                                 engine::Precision precision = engine::Precision::Double) {
  ubot::Robot r = ubot::buildNamedRobot(desc(), robot);
  r.model.options.precision = precision;
  const ubot::FitnessOracle o(std::move(r), c, {10.0, 1.0});
  const int count = static_cast<int>(genes.size()) / o.geneCount();
  std::vector<double> out;
  for (const ubot::BehaviourRecord& r : o.evaluate(genes, count)) {
    out.push_back(r.distance);
    for (const ubot::CogSample& s : r.cog) {
      out.push_back(s.x);
      out.push_back(s.y);
    }
    out.push_back(r.mean_contacts);
    out.push_back(r.failed ? 1.0 : 0.0);
  }
  return out;
}

// The final state of every lane: joint angles and rates, root pose and twist.
std::vector<double> finalStates(const engine::BatchState& s, const engine::Model& m) {
  std::vector<double> out;
  for (int l = 0; l < s.lanes; ++l) {
    for (int j = 0; j < m.numJoints(); ++j) out.push_back(s.q(j, l));
    for (int j = 0; j < m.numJoints(); ++j) out.push_back(s.qd(j, l));
    for (int k = 0; k < 3; ++k) out.push_back(s.root_p(k, l));
    for (int k = 0; k < 4; ++k) out.push_back(s.root_quat(k, l));
    for (int k = 0; k < 3; ++k) out.push_back(s.root_w(k, l));
    for (int k = 0; k < 3; ++k) out.push_back(s.root_v(k, l));
  }
  return out;
}

// Rows of gene vectors spread over their ranges.
std::vector<double> spreadGenes(const std::vector<ubot::GeneRange>& ranges, int count) {
  std::vector<double> g;
  for (int i = 0; i < count; ++i)
    for (std::size_t k = 0; k < ranges.size(); ++k)
      g.push_back(ranges[k].lo + (ranges[k].hi - ranges[k].lo) * std::fmod(0.291 * (i + 1) + 0.173 * k, 1.0));
  return g;
}

// Golden values, in the order of the tests below.
const std::vector<double> kWorm8Wave = {  // worm-8 wave
   0.929487955892459, -0.1354678390749262, 1.264339058314255e-06, -0.23783727278218614,
   -9.333077107445453e-05, -0.3141927214724987, -0.00014689697062396416, -0.4076886464900031,
   0.00017857998445188373, -0.4967983821597935, 5.207065517298095e-05, -0.5831394967733133,
   0.00036425288712522974, -0.674828332738768, 0.00041565140508752034, -0.7697332822458669,
   0.0007416282457180901, -0.8481029155022737, 0.0006902178500339646, -0.9294876990792935,
   0.0006909482053769618, 6.8634, 0, 1.2219175550239467,
   0.09911557725564535, 0.00016970295765621017, 0.2231371630964023, 0.00021290023790755018,
   0.34724060613189056, 0.00030866584267362875, 0.47178550741572733, 0.00042482469861607593,
   0.5965053266890021, 0.0005722285840995793, 0.7229819577372427, 0.0005475515712824958,
   0.8478306531094901, 0.0005307960723184453, 0.9728850991585478, 0.0005286974477057152,
   1.0967225331646286, 0.00032081047895594537, 1.2219175355922691, 0.00021791699180674293,
   5.7614, 0, 0.0029710381074789984, 0.00499877559985662,
   -2.684724351674708e-05, 0.002959185419360244, -5.6223060931880025e-05, 0.001791709034571265,
   -8.494091578230769e-05, 0.001751181119646561, -9.231451566375162e-05, 0.0007528171771007397,
   -0.00017269342437000398, -0.0001195378295009153, -0.0002486176347451766, -0.0011664287740749124,
   -0.00033528254845779156, -0.0020567002571195703, -0.0004113217069195106, -0.002032661760436816,
   -0.00043035489257841253, -0.002933485588813456, -0.0004708818708722618, 26.189,
   0,
};
const std::vector<double> kWorm8TwoJointWave = {  // worm-8 two-joint-wave
   1.46670543508905, -0.04748189393599722, -0.15821833236904814, -0.07369429331495803,
   0.00017723010115794358, -0.1087522459833205, 0.46850813686046733, -0.28765894384041135,
   0.6595655972721172, -0.5094780637537313, 0.6236642981634796, -0.7403100442445705,
   0.9530170271197145, -0.727422914571338, 0.8668990140052937, -0.8146394576671866,
   0.9581597205786797, -0.9331870371548314, 0.9931405436153053, -1.063252822923682,
   1.0103060268377009, 5.2265, 0, 2.488709597505005,
   -0.0630698712245168, -0.3075753039512979, -0.0035693346987142327, -0.5496831318521875,
   0.047495828261381656, -0.7943684516408179, 0.10442274178353028, -1.032586321949456,
   0.17184913396579693, -1.2687129456900812, 0.24549267335305303, -1.5055441988562157,
   0.33055039943424036, -1.7346204345353349, 0.42833273597084376, -1.9557654693594877,
   0.5281314796480654, -2.1814274637516577, 0.6361310535902667, -2.4060367294311327,
   2.3369, 0,
};
const std::vector<double> kFourLeggedIndependent = {  // four-legged independent
   0.5993502264905695, 0.006970858447885114, 0.07549391422502005, 0.04819382857273695,
   0.11977239425853799, 0.09059703506333784, 0.16251728026714124, 0.13475563972526278,
   0.20503148001550983, 0.1824875292429295, 0.24388700705819827, 0.23044757171320585,
   0.2821011163561831, 0.28009169888190205, 0.31849531348344334, 0.33134531282886504,
   0.35097470452448615, 0.383357864053618, 0.38260349937278876, 0.43645549722053417,
   0.4107642790461133, 2.4489, 0, 0.20641015473946875,
   -0.01655675606217978, 0.02776307524627737, -0.026222869958562676, 0.044749879439184875,
   -0.035056409802087546, 0.06219368822059981, -0.04309720292939113, 0.08001171167289264,
   -0.05026592353209503, 0.09820317137590708, -0.056610440875253416, 0.11669324169384654,
   -0.062051885989587136, 0.1354738295923934, -0.06664488803283114, 0.15447489124263497,
   -0.07031165557170324, 0.17368099936449363, -0.07311312134590425, 0.19302751997223222,
   3.903, 0,
};
const std::vector<double> kWorm16Wave = {  // worm-16 wave
   1.5377605226283397, -0.09692658534005116, 0.0001588752773640207, -0.33456241067886316,
   0.00022884917462214405, -0.4818858007820891, 0.00046474096728542596, -0.62324848022592,
   0.0006484151778806145, -0.786951235512526, 0.0007169663483328941, -0.887863883311807,
   0.00037904014116667175, -1.0134237656181688, 0.0007966748918250066, -1.253738506623783,
   0.0008184851024811132, -1.3999564396212907, 0.0006015550940502979, -1.5377604425189917,
   0.0004963647645792422, 12.539, 0, 0.0429564029245027,
   -0.004156160759659855, -0.0006438222298784261, -0.008544051811639086, -0.0007075614241989582,
   -0.012935626317212678, -0.0006837752649793919, -0.017256524332448286, -0.0007787530383059429,
   -0.021501357650331787, -0.0007518348906305195, -0.025822285071283257, -0.000666214772603701,
   -0.029979683823635472, -0.0006065136865087823, -0.034419708833215434, -0.0007381656647039844,
   -0.03878659380284155, -0.0009357852818735887, -0.04294706358676592, -0.0008957016727175265,
   38.2811, 0,
};
const std::vector<double> kElevenLanes = {  // eleven lanes of worm-8 two-joint-wave
   0.7723913211118337, 1.4176687615963748, 0.25128493218252335, 0.43995614306424663,
   1.0558488842038516, 1.0407439741157003, 0.8858238805487895, 0.9319088712877487,
   1.014857536722767, 0.22531291706768675, 0.1923654869131086,
};
const std::vector<double> kFinalStateOfTwoWorms = {  // final state of two worm-8s
   0.037589490348748776, 0.12093376682922087, 0.1239578007820325, 0.20586702686243938,
   0.041127192970438105, 0.07021862735427518, -0.05247504403181274, -0.09075491666137166,
   0.098935280452923, 0.1589878960658862, 0.3105631690153394, 0.4746269386523476,
   0.5383959990849777, 0.5904621063270122, 0.5537971634862147, 0.5153436414703165,
   2.7059725529076, 3.2739257467119462, 1.7473432972934844, 4.029315438789301,
   0.8098280404875969, 1.5888482750123276, 0.21423043356123733, 0.21630190521313214,
   0.0892754136185109, 0.2844337345595185, 1.2472322875596824, 2.471932555645216,
   0.13971696121931082, -0.502535117910887, -1.1775987279534301, -1.750688491931198,
   -0.5995594842458235, 0.4699342173376002, 0.05564607426493418, -0.168160845985512,
   0.6156734330374074, 0.7466886937618602, -0.18741437601629457, -0.3776278710466762,
   -1.6778500885924434, 10.136253821974176, 0.8832626672818444, 0.20752801836472676,
   -0.05799077046726956, -0.5277534251347391, -1.2941131217457642, 0.5842067945553245,
   0.3732903542340516, -0.4054372259462413, -0.05322776559329498, -0.7624195262212108,
   -1.3821143974674472, 0.6277655604281396, 0.17964574822188417, -0.7750280354324917,
   0.20153938473427652, -1.0210833503061016, -1.1541302839770358, 0.5663903811774813,
   -0.08652335939418525, 6.2796600995991145, 2.5732914209711337, -1.4281008981275503,
   3.885039511713937, -0.30948562121793816, -5.095501923241628, 6.145800878219151,
   0.7802866805369518, 0.4228098196605785, 4.622785452458576, -3.7283003360913094,
   -4.3959328146506085, 4.908603758349405, -4.507473477993191, 1.7684456385738674,
   6.630906261050405, 0.7851598978373893, -2.522106648705969, 0.04219387074942358,
   0.6406666402090138, -0.3024008256660456, 0.057666792400177365, 0.7034021167256059,
   4.921772896420887, 1.1932012034090695, -1.2628491323817017, 0.3191399757044141,
   -0.2580596224679421, 0.11455646799403638,
};

const std::vector<double> kWorm8WaveInFloat = {  // worm-8 wave in float
   0.9385329683969478, -0.1375469808478622, -0.00013377742902364692, -0.2361253894519011,
   -0.0003703892429183871, -0.34358851344520625, -0.00029994447731382563, -0.426210921447971,
   -0.00045106767467642886, -0.5086480438208247, -0.0006555308741733065, -0.5977193917670514,
   -0.0005966818518929404, -0.6931778660996141, -0.00041183722980681054, -0.7685722040343882,
   -0.0005387142887977002, -0.8631582518698052, -0.0004049915010571805, -0.9385326375017334,
   -0.0007881066082501113, 6.8587, 0, 1.2215625895395184,
   0.09802076713707575, -2.1485529672611613e-05, 0.22157333240730082, -0.00020993887588471736,
   0.34548829387998803, 3.343037301942371e-05, 0.46996991481406125, 9.526031561884714e-05,
   0.5946059187565256, 6.638709061560013e-05, 0.720538210693271, 7.130802426893462e-05,
   0.846546950837916, 5.1695071830672865e-05, 0.9709946039916564, 9.509495637079545e-05,
   1.0964407424222435, 0.00017007590094962437, 1.2215625741641623, 0.00019381413639513108,
   5.7603, 0, 0.0025796312374140136, 0.0047849981844393374,
   -3.954403894004913e-05, 0.0031430045746684288, -4.4456928499447395e-05, 0.002050493814086618,
   -5.6636236019304216e-05, 0.0013281159593194758, -8.307938164984077e-05, 0.0006763449808746547,
   -5.2958833086944444e-05, -8.163719446407924e-05, -3.687064026778133e-05, -0.0007908579071864708,
   -2.0841391867673353e-05, -0.0015899765985354364, -1.9030740449882973e-05, -0.0017565698609630642,
   5.220503658219844e-06, -0.002579491125354383, -2.6885967718027847e-05, 26.2321,
   0,
};
const std::vector<double> kSeventeenLanesInFloat = {  // seventeen lanes of worm-8 two-joint-wave in float
   0.6873815193068604, 1.390305545086843, 0.26660139661729915, 0.8816107751156428,
   1.0448117865026096, 1.0092673180282357, 0.6914389115069418, 0.9450813924876791,
   1.0039236602757964, 0.22479052278261402, 0.16116001718429065, 1.9924318370152725,
   0.6492693717599225, 0.08257084353768927, 1.6858631799552932, 0.2672251665768918,
   0.42062214217832605,
};

}  // namespace

TEST(GoldenBits, Worm8Wave) {
  expectGolden("worm-8 wave", oracleValues("worm-8", ubot::ControllerType::Wave,
                                           {-0.3, 1.2, 0.9, 0.2, 0.8, -1.5, 0.6, 0.4, 2.5}),
               kWorm8Wave);
}

TEST(GoldenBits, Worm8TwoJointWave) {
  expectGolden("worm-8 two-joint-wave", oracleValues("worm-8", ubot::ControllerType::TwoJointWave,
                                                     {0.1, 0.5, 0.3, 0.2, -0.4, 1.0, 2.0, -1.0}),
               kWorm8TwoJointWave);
}

TEST(GoldenBits, FourLeggedIndependent) {
  const std::vector<double> genes = {0.3, 0.8, 0.0,  0.3, 0.8, 1.57, 0.3, 0.8, 3.14, 0.3, 0.8, -1.57,
                                     -0.2, 1.1, 0.5, 0.4, 0.6, -2.0, 0.0, 1.4, 1.0,  -0.5, 0.9, 2.2};
  expectGolden("four-legged independent", oracleValues("four-legged", ubot::ControllerType::Independent, genes),
               kFourLeggedIndependent);
}

TEST(GoldenBits, Worm16Wave) {
  expectGolden("worm-16 wave", oracleValues("worm-16", ubot::ControllerType::Wave, {-0.3, 1.2, 0.9, 0.5, 0.7, 0.4}),
               kWorm16Wave);
}

// Eleven robots in one batch (more than one block, the last one padded):
// every lane's distance.
TEST(GoldenBits, ElevenLanesInOneBatch) {
  const ubot::Robot r = ubot::buildNamedRobot(desc(), "worm-8");
  const ubot::FitnessOracle o(r, ubot::ControllerType::TwoJointWave, {10.0, 1.0});
  std::vector<double> distances;
  for (const ubot::BehaviourRecord& rec : o.evaluate(spreadGenes(o.geneRanges(), 11), 11))
    distances.push_back(rec.distance);
  expectGolden("eleven lanes of worm-8 two-joint-wave", distances, kElevenLanes);
}

// The whole final state of two robots after a 10-s episode.
TEST(GoldenBits, FinalStateOfTwoWorms) {
  const ubot::Robot r = ubot::buildNamedRobot(desc(), "worm-8");
  std::vector<double> last;
  const long steps = std::lround(10.0 / r.model.options.dt);
  ubot::runEpisodes(r, ubot::ControllerType::TwoJointWave, {0.1, 0.5, 0.3, 0.2, -0.4, 1.0, 2.0, -1.0}, 2, {10.0, 1.0},
                    [&](const engine::BatchState& s) {
                      if (s.steps == steps) last = finalStates(s, r.model);
                    });
  expectGolden("final state of two worm-8s", last, kFinalStateOfTwoWorms);
}

// Float lanes: the wave case, and seventeen robots (two float blocks, the
// last padded), every lane's distance.
TEST(GoldenBits, Worm8WaveInFloat) {
  expectGolden("worm-8 wave in float", oracleValues("worm-8", ubot::ControllerType::Wave,
                                                    {-0.3, 1.2, 0.9, 0.2, 0.8, -1.5, 0.6, 0.4, 2.5},
                                                    engine::Precision::Float),
               kWorm8WaveInFloat);
}

TEST(GoldenBits, SeventeenLanesInFloat) {
  ubot::Robot r = ubot::buildNamedRobot(desc(), "worm-8");
  r.model.options.precision = engine::Precision::Float;
  const ubot::FitnessOracle o(r, ubot::ControllerType::TwoJointWave, {10.0, 1.0});
  std::vector<double> distances;
  for (const ubot::BehaviourRecord& rec : o.evaluate(spreadGenes(o.geneRanges(), 17), 17))
    distances.push_back(rec.distance);
  expectGolden("seventeen lanes of worm-8 two-joint-wave in float", distances, kSeventeenLanesInFloat);
}
