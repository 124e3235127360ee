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
   0.9464200737784515, -0.1417937266901655, 5.040660577859983e-07, -0.24486118621717717,
   5.512824882808297e-06, -0.3383748267085204, -6.657273964659724e-05, -0.4064603037776467,
   -0.00017111825697814593, -0.520517593042533, 4.610309322442333e-05, -0.6154059693898917,
   -7.409283978013681e-06, -0.6760178567563004, -0.00014841530025500748, -0.7738837462548835,
   -0.00015932843907910858, -0.865318459900042, -7.826613905160412e-05, -0.9464200631078842,
   -0.00014211853553836544, 6.8937, 0, 1.1997208927373368,
   0.09775159788512688, 6.313743692879358e-05, 0.2187366908427414, 0.00019457890309689655,
   0.3411159414880096, 0.00036679897963694437, 0.4627864341849621, 0.00034419514141047425,
   0.5877022797493043, 0.0004486784908100763, 0.7096297561668106, 0.00045015956207149655,
   0.8320286838763364, 0.00026027034731221756, 0.9524858895786907, 4.1972767634319104e-05,
   1.0753961936722451, -4.1113828091772844e-05, 1.1997208834392423, -0.00014936611563228495,
   5.6214, 0, 0.002948214674735118, 0.005008636573233249,
   2.1830106264944271e-13, 0.003406469077469887, -3.024606403230465e-09, 0.00223292609778869,
   -4.639336151538419e-06, 0.0012595616408450638, 2.1164806859499914e-05, 0.0004998350855806022,
   3.0673765574540566e-05, -0.00021304268997668352, 5.30984410165017e-05, -0.0009139743190866856,
   7.784465964768033e-05, -0.0015530968814477797, 0.00011499921994261759, -0.002248395340249232,
   0.0001426067128876309, -0.0029425775965711276, 0.0001822274855261462, 26.218,
   0,
};
const std::vector<double> kWorm8TwoJointWave = {  // worm-8 two-joint-wave
   1.1030442568739833, -0.04062441332664091, -0.14686796250142045, -0.066357833736015,
   0.03471805396912909, -0.22759312430080092, 0.2761777119521003, -0.2968910239789556,
   0.1751482477221891, -0.2883236335926807, 0.12365832330954893, -0.3020833497863671,
   0.31227422595306326, -0.3569542646427125, 0.47226224733983113, -0.4608615383011033,
   0.6032214263892268, -0.6036001084970513, 0.7064450939508388, -0.7614866053378525,
   0.7980255525443478, 5.1242, 0, 2.4561781321305203,
   -0.07007479502193137, -0.30292276349749414, -0.004671809713932662, -0.5469995553652169,
   0.0496493631827124, -0.7872752524937261, 0.10900105674438698, -1.027876466736296,
   0.18156518002420274, -1.2592924373771734, 0.2663688617926363, -1.4892373965852774,
   0.37153823593164026, -1.7120045949301395, 0.4895352811112865, -1.9270676451293844,
   0.6244239505274218, -2.1345991518141623, 0.7504616402221775, -2.3387215189738195,
   2.3305, 0,
};
const std::vector<double> kFourLeggedIndependent = {  // four-legged independent
   0.5397043186462668, 0.008777839391840764, 0.07762339910351224, 0.04603644542818157,
   0.1167929419808633, 0.08685471030120319, 0.15403905359809575, 0.12909753817953418,
   0.18953242208444057, 0.17516903746866663, 0.22024251891428964, 0.22224355233461396,
   0.24810349432733134, 0.27149149379565407, 0.2741241289047279, 0.3224988420904419,
   0.2949971222601444, 0.37480002277104557, 0.3135566768730551, 0.4281318448550981,
   0.328609000160375, 2.383, 0, 0.19936127121382272,
   -0.01570207132503397, 0.031190962870028663, -0.023621532643222788, 0.0477475959551623,
   -0.031055257047345533, 0.06452725964852982, -0.037998291940397125, 0.08151583198830532,
   -0.04444477541759972, 0.09869896832639288, -0.05038926387935382, 0.11606215871771612,
   -0.055826737624672475, 0.13359074117339126, -0.06075260509074736, 0.15126991404267157,
   -0.06516270673002392, 0.16908474851202254, -0.06905331852286142, 0.1870202012109163,
   3.8166, 0,
};
const std::vector<double> kWorm16Wave = {  // worm-16 wave
   1.678925774025202, -0.10442986471175808, 2.6809572371605746e-05, -0.35674340799868265,
   8.505883575290411e-05, -0.5009808503665044, -7.192138614009653e-05, -0.6306607192459853,
   -0.00013525969211703836, -0.8685939411099052, -0.00018060441480084797, -1.0003665142036051,
   -0.00014411982974789914, -1.12802657458817, 0.00017041484203201554, -1.3861842740597983,
   0.0002471089640601739, -1.5460504864848108, -3.0064147052175126e-05, -1.678925771081743,
   -9.941679288345823e-05, 12.5164, 0, 0.04412940067165539,
   -0.004114298288487861, -7.080674896122981e-05, -0.008469455878451937, 2.8957636367115986e-05,
   -0.01277094332876727, 4.3614429439176256e-05, -0.01771400976544757, 1.1317309938847807e-05,
   -0.02191679344909736, -2.4114256160073344e-05, -0.025873580170057586, -3.066209844883144e-05,
   -0.030744501028343585, 3.553752926825816e-05, -0.03569500926447522, -3.561591830265461e-05,
   -0.03993343303377883, -1.4438802130975045e-05, -0.044129388195629504, 3.318311219022174e-05,
   38.1198, 0,
};
const std::vector<double> kElevenLanes = {  // eleven lanes of worm-8 two-joint-wave
   0.6362609495679179, 1.4534676739794838, 0.09574883488023003, 0.36317858290147553,
   1.0825681852311027, 0.9469588990397414, 0.46023814915241146, 0.9192583781639172,
   1.25654099548284, 0.16338472724585087, 0.13473113502592363,
};
const std::vector<double> kFinalStateOfTwoWorms = {  // final state of two worm-8s
   0.033403746432259955, 0.1197408434815762, 0.11322277059582889, 0.18373782928418483,
   0.02678956181196135, 0.04661294924015129, -0.05022258569362078, -0.09065080254654477,
   0.16434786720490824, 0.2705563557048471, 0.34175232871624633, 0.5093126219381396,
   0.5497454498968075, 0.5831443720432652, 0.5554132574707833, 0.5144061574474758,
   2.6269883361076776, 3.3711186362285495, 1.7238577311699523, 3.8171819625308596,
   0.7211896029484978, 1.3738325788198849, -0.5346739247173612, -1.060622853003885,
   0.3762459394998849, 0.7480164022082215, 1.1851685147795992, 1.667282313940753,
   0.21426706595926212, -0.2080426348984471, -1.1347058181536533, -1.7204201654675797,
   -0.13446215660359462, 0.25059091225308344, 0.05600659001370693, -0.13844316713705965,
   0.503230489986943, 0.8273257149617126, -0.2076649339287995, 0.024439730856715018,
   -1.1353025408178357, 8.847363608887262, 0.3930043073550477, 0.3633142192763677,
   -0.0556498305699996, -0.52802666745494, -1.2945094783812467, 0.5829290993895788,
   0.3711391753564147, -0.40936968904470594, -0.0649686588762818, -0.7653416215677794,
   -1.3890744720545423, 0.6173204986749175, 0.17585263717123123, -0.7921968456629709,
   0.19468237597555726, -1.0236758441578941, -1.1449259039192814, 0.5657144403714769,
   -0.08663526743492224, 6.227151249843725, 2.6084536752873984, -1.3854372299373967,
   3.817061142860837, -0.32675903869408984, -5.348549067892819, 5.991919009766126,
   0.7413560758117141, 0.394357812951486, 4.41730002007499, -4.227644792811511,
   -4.158868314418863, 4.823252055727747, -4.525613584707704, 1.608479236615205,
   5.4259271416769295, 0.9244368108590243, -2.5171835827415694, 0.04219404288537858,
   0.5834872587673415, -0.30482469316624805, 0.03381192890948506, 0.7519848926379412,
   4.745552783805731, 1.9970951902258904, -0.7935723345153304, 0.4684688534907823,
   -0.32922454396176715, 0.11262751284142046,
};

const std::vector<double> kWorm8WaveInFloat = {  // worm-8 wave in float
   0.9521029923014743, -0.13796266097486187, 3.1275652806661986e-05, -0.2507216013525919,
   -0.00027137312785001426, -0.34313174167760674, -0.00024054118235424383, -0.42352259225266364,
   -7.716061588439838e-05, -0.5222837473546789, -0.00021984968092158075, -0.6007791362249002,
   -0.000217963546559669, -0.7049159782296491, 0.00017432204552037575, -0.7891698328333487,
   0.000346225797127648, -0.8756072319476932, 0.00034043006331942606, -0.9521029152368828,
   0.00038307551532167983, 6.8566, 0, 1.1970503719985546,
   0.09937910176653719, 9.152106972061834e-05, 0.22100509710673577, -3.959591588807871e-05,
   0.34497545973912447, 5.559012745515898e-06, 0.4656074319639263, 0.0001923055584772615,
   0.587421055528969, 0.00024631967142765176, 0.7100597354923899, 0.000143532153118004,
   0.8323793736011211, 0.00026511984581528594, 0.9539741710914553, 0.00012560722454034733,
   1.0756373987162788, 4.841842801114765e-05, 1.197050367841205, 9.976529248109867e-05,
   5.6164, 0, 0.003320236431563259, 0.005006428498498416,
   -2.0929092171970362e-05, 0.003237489149997108, -4.4469620489542516e-05, 0.0020286591257737685,
   2.0585300630281994e-05, 0.0011414682826230704, 3.4286703602029914e-05, 0.0003293795341020589,
   4.6136283818773374e-05, -0.0004389521866584589, 4.6095733776684926e-05, -0.0011956265357551121,
   7.344286105593305e-05, -0.001905737914673633, 6.56883908060537e-05, -0.0025953549352535354,
   7.821678864973272e-05, -0.0033188368718429784, 9.639387727151887e-05, 26.2178,
   0,
};
const std::vector<double> kSeventeenLanesInFloat = {  // seventeen lanes of worm-8 two-joint-wave in float
   0.7514406277676459, 1.4281170665512735, 0.2720780991181642, 0.7347083821692995,
   1.0694725318068734, 0.9601006202090534, 0.5635296252199496, 0.8970876478663593,
   1.2360560708902038, 0.16291657160983572, 0.13721616229548678, 1.9959979967955752,
   0.49914011999163044, 0.23701871693818033, 1.6603338334324158, 0.0719485356564844,
   0.5363110190305524,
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
