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
   1.030627310549456, -0.14674230124276483, -8.200763259733205e-06, -0.2760160226602254,
   1.2614313209878509e-05, -0.35689777979020193, -0.00013576654791457846, -0.4666632095828324,
   -0.00026244796819652373, -0.5527689131063532, -0.000597989126368231, -0.6638023628416839,
   -0.0005318261697840965, -0.7543343224101402, -0.0006173559397795864, -0.8450434443206152,
   -0.0007034066423282638, -0.9229193032206308, -0.0005883701864684701, -1.0306270196091591,
   -0.0007744042528062136, 7.1243, 0, 1.2372417613390825,
   0.10258220926486361, -5.7736609514354527e-05, 0.22889882768400494, -3.587847093447982e-05,
   0.35480863489254133, 2.4481620095982156e-05, 0.4810462524889778, -1.7832026547318829e-06,
   0.6074159356219311, 2.2017999096604333e-05, 0.733241930403369, 9.269800996810338e-05,
   0.8590756813950917, 0.00017000854489459313, 0.9852012791829488, 0.00019280298304155381,
   1.111377284870386, -0.00017293372320148926, 1.2372417552374704, -0.0001228752978900397,
   5.9871, 0, 0.007349898554585118, 0.0036957804071400258,
   8.631643370350316e-09, 0.0008572543631442109, 2.253949605007836e-05, -0.0007908392481870141,
   5.1780912044705556e-05, -0.0008325211535542554, 4.2679239785736896e-05, -0.002591989091755842,
   1.1264402766825506e-05, -0.0026425770323443842, 7.207281157977258e-06, -0.004362448869455804,
   -8.987652542284185e-06, -0.005771821816719536, -2.9964969182713637e-05, -0.005732080934905848,
   -3.7416299688853177e-05, -0.0073497045297076236, -5.340495002940818e-05, 26.3556,
   0,
};
const std::vector<double> kWorm8TwoJointWave = {  // worm-8 two-joint-wave
   0.8447122434561325, -0.04534179690023965, -0.14664463248727136, -0.08257423152579002,
   -0.2147712580001309, -0.054570075874661006, -0.1465749156998258, -0.060472753983297434,
   0.02828089819244889, -0.11790473278979041, 0.1812844467438858, -0.2299688741061433,
   0.30164896338445857, -0.377923333501696, 0.3764087751655438, -0.5372602640529682,
   0.3937633225990186, -0.6869085336781484, 0.3496082135194156, -0.807585404191389,
   0.24767839869823788, 5.8587, 0, 2.1837621947884727,
   -0.04658618281238336, -0.30226634296858107, 0.02214008685732216, -0.519582555432233,
   0.10602572170046665, -0.7291676253440821, 0.2100533307415431, -0.9282989588801278,
   0.33300429564094935, -1.1156779977128253, 0.47550129823434717, -1.291240563384407,
   0.6347075559253892, -1.4522443268294327, 0.8079063392730492, -1.594556517039387,
   0.9962012862307414, -1.7203506409817888, 1.1946224081881038, -1.8280302582950376,
   2.8515, 0,
};
const std::vector<double> kFourLeggedIndependent = {  // four-legged independent
   0.5332103405548183, 0.0071508675889828816, 0.07419950093724487, 0.040365584702051746,
   0.11664581869843205, 0.07565655662207214, 0.1563815673129093, 0.11355103580208613,
   0.1937597191021326, 0.15228245344614266, 0.23112717346307488, 0.1925265683917985,
   0.26589967877785253, 0.23521043254314739, 0.2977107207017733, 0.2787177650773786,
   0.32938991657530997, 0.3233660354631007, 0.3582905833354588, 0.37002307129595735,
   0.3839221196848291, 2.4964, 0, 0.1842161221114727,
   -0.015152840836707981, 0.03200097944872844, -0.02237833695230665, 0.04687650180542292,
   -0.029479296440490965, 0.061813735837325474, -0.03645598689959177, 0.07680941467502442,
   -0.04330792722070074, 0.09186250430472562, -0.05003464502024757, 0.10697196694283523,
   -0.05663567654793477, 0.12213676091947584, -0.06311056671775833, 0.1373558407492736,
   -0.06945886914039054, 0.15262815720452488, -0.0756801461545801, 0.16795265738835577,
   3.9796, 0,
};
const std::vector<double> kWorm16Wave = {  // worm-16 wave
   3.010024943680365, -0.10798710738611494, 8.429967823183009e-06, -0.3836681922109998,
   -0.00031855125839196465, -0.7213365546246391, -0.0009208540151807801, -1.062691316437248,
   -0.0013219295780004083, -1.363710169213317, -0.0017705808443716554, -1.6811016360788218,
   -0.0018343548183742616, -2.016692442613323, -0.0022440097608917874, -2.3388590021135998,
   -0.0023397471173867246, -2.674246159848744, -0.0025359172993078497, -3.01002407619447,
   -0.0022852368830291276, 9.0562, 0, 0.04638515124354078,
   -0.003863011892388357, -2.664539822399031e-05, -0.008544683179636525, -2.9805924207334852e-05,
   -0.012937901299415522, -9.148385610803354e-06, -0.017726111550574686, -1.5466157733568073e-05,
   -0.022431710815279615, -5.168934639665382e-05, -0.027225213598705, -6.0935108014632285e-05,
   -0.03206052761141809, -4.563323961017748e-05, -0.036794901845421446, -6.505230257839665e-05,
   -0.041573991078742045, -1.4350469084634305e-06, -0.046385127179243035, -4.724882645707173e-05,
   39.4192, 0,
};
const std::vector<double> kElevenLanes = {  // eleven lanes of worm-8 two-joint-wave
   0.7578391104683166, 1.2057393212259733, 0.2554585408737175, 0.6868783323307089,
   1.1155098607923686, 0.7308723341911214, 0.4021121710723642, 0.8199195987459563,
   0.8230410767311652, 0.1807719237305247, 0.1563071271536092,
};
const std::vector<double> kFinalStateOfTwoWorms = {  // final state of two worm-8s
   0.03573633039706124, 0.11740511402395552, 0.11798752721636947, 0.1967852871504111,
   -0.0002915471406092565, -0.00029498847407243055, 0.0010504755084164363, -0.0006343280435206799,
   0.15139555593016663, 0.2531643039572252, 0.328984204272689, 0.5036793906790517,
   0.5485369827034207, 0.5888960014476007, 0.5553154016863953, 0.5154174494005235,
   2.6437502665250667, 3.3715374652399777, 1.532263969137355, 3.721894995230787,
   0.669583400672237, 1.3187981028070208, -0.47917828079208596, -0.943628204121887,
   0.2353430223580741, 0.792720273447324, 1.1259287094546235, 2.0429312628165186,
   0.2508277940179092, -0.3424330868880245, -1.1360780426194739, -1.7615284076467612,
   0.2954660167647369, 0.04607951258942962, 0.055688438168882144, -0.00264207567947801,
   -0.024932392263452948, 0.9688035023689874, -0.24655865235215096, 1.4074840493944853,
   -0.49380781350812214, 8.980932378530971, -0.11359300767993574, 0.6651832498714997,
   -0.06593347072374599, -0.5284992078771623, -1.2963914393563583, 0.5931450723502697,
   0.38513774258629035, -0.456526435375507, 0.042900963542450085, -0.7429250327807368,
   -1.3832786635909506, 0.6412855066165011, -0.06708008887473349, -0.7838480871767153,
   0.153886710258828, -1.029502174877587, -1.1243949002665725, 0.5536414966244458,
   -0.08982295749883708, 6.224345763522672, 2.6964777336227286, -1.9921272316122511,
   4.158030631412717, -1.2163949103269962, -3.2191397034470213, 6.375916465292537,
   1.3101906873684601, 0.21307664133640447, 5.315195380992048, -4.71730085192489,
   -4.483014562956019, 4.773620224271682, -3.688671013544514, 1.7672185282902926,
   6.885065656093546, 1.541223591315506, -2.208569367146239, 0.047428051796698845,
   0.35083837412761076, -0.3436369403441721, -0.05438898033910412, 0.8694066524291513,
   3.083233810515807, 6.279135061653384, -2.4505570413493896, 0.17209257615777757,
   -0.09759528271489891, 0.12660958645366138,
};

const std::vector<double> kWorm8WaveInFloat = {  // worm-8 wave in float
   1.0138263503624323, -0.14839103131360742, 2.008756910102535e-05, -0.2699581739004716,
   -3.899960448487758e-05, -0.36158390959276754, 0.00010172745036478856, -0.46749224719337046,
   0.00043283282807112823, -0.5470166140299544, 0.0006739348168045676, -0.637596999786806,
   0.0008629024459825668, -0.7485001921306225, 0.0009832270465258606, -0.8362678836780983,
   0.0008296881357831042, -0.9120703414962786, 0.00082734892546619, -1.0138258147679777,
   0.0010421128804421116, 7.1548, 0, 1.23519440300568,
   0.10139070533975514, 1.0242176985557308e-05, 0.22784336667016591, 4.6411762938372065e-05,
   0.3537440381327581, -0.00011764850486438658, 0.47948519994655414, -0.00018084375795380573,
   0.6053528586188219, -0.00020079367384112426, 0.7312021080908253, -0.00013381681301777187,
   0.8574884778594556, -7.986938776073985e-05, 0.9832914590506889, -0.0001096226511734179,
   1.1093823249247303, -1.5140309676112221e-05, 1.2351944025650177, -3.299404825834456e-05,
   5.9863, 0, 0.006425434288903739, 0.003224500533558161,
   3.8113533692639336e-05, 0.0004401770225149759, 7.51508326174332e-05, -0.0011926414354354042,
   9.655568174454789e-05, -0.00123209424720494, 3.408752323978219e-05, -0.003067699493971121,
   4.119264043242009e-05, -0.00303070062698918, 4.5156551378168e-05, -0.004763001363671804,
   6.92006989974448e-05, -0.004731183055121657, 7.488723789328895e-05, -0.006392418075411466,
   7.93424010233122e-05, -0.0064250064418091, 7.414865967410855e-05, 26.3492,
   0,
};
const std::vector<double> kSeventeenLanesInFloat = {  // seventeen lanes of worm-8 two-joint-wave in float
   0.661775702193905, 1.1953834582721572, 0.2564248595473267, 0.1286769180936965,
   1.1067306010873998, 0.7127487715964869, 0.9230196092543244, 0.8449234192514121,
   0.8516723916076692, 0.18087735877059238, 0.1265507783220699, 1.883271635047831,
   0.35853426175593567, 0.09068154819855075, 1.6126662396177407, 0.0994194443635322,
   0.4376398116336832,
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
