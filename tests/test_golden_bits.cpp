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
   0.9998776622516422, -0.13603797688165736, 5.641986874924357e-05, -0.2576475093498173,
   -0.00023338453711182024, -0.339889980576069, -0.00029383589605652146, -0.43771843758352,
   -0.00035684957057243924, -0.5279606526967988, -0.0004936526494264252, -0.616384298162598,
   -0.0004906170162206698, -0.6979325198583466, -0.00041162303137047025, -0.8124617032767338,
   5.9405199728683467e-05, -0.9057547573883532, 0.00021308236120088872, -0.9998776572237935,
   0.00010027196551943879, 7.0396, 0, 1.2133619185151021,
   0.09672372135272744, 6.681351904391488e-05, 0.221917248562305, 0.00014699152177726637,
   0.34716862087968714, 0.0003395018847658691, 0.4701261097042688, 0.00021154526611858674,
   0.5943461903955591, 3.060411841605918e-05, 0.7194402131921991, 0.00021582496726255796,
   0.8416583052178968, 0.00028712407306617565, 0.9650869988323301, 7.706685408080845e-05,
   1.0901243334175743, -1.728979915252294e-05, 1.2133619184941855, -7.124540137099857e-06,
   5.7615, 0, 0.002572866509978002, 0.00503867346560849,
   -4.623688333266463e-05, 0.0031890788469555176, -6.419550485089539e-05, 0.0019460294235050801,
   -0.00028972286863190015, 0.0018918084734037555, -0.00032222997052204093, 0.0008690709096552673,
   -0.0004868743351358502, 0.00013473673070185654, -0.0005096515237156087, -0.000484107368302622,
   -0.0005332109124476807, -0.0010891484075383762, -0.0005690125810081091, -0.0018037761592418766,
   -0.0006106436608884175, -0.0024897043575390354, -0.0006488561398472893, 26.193,
   0,
};
const std::vector<double> kWorm8TwoJointWave = {  // worm-8 two-joint-wave
   1.342270293246481, -0.05741316295460053, -0.1556033228025474, -0.08586421969967384,
   -0.08438582064220596, -0.12973276890172536, 0.17878518648107078, -0.2018119402356917,
   0.595914327973763, -0.2930552494078912, 0.8199335579893079, -0.3683500296549813,
   0.906368629318815, -0.46643042296470216, 0.9716395734254035, -0.5988271903463458,
   1.0352529081743562, -0.7317614991588222, 1.0568915739065718, -0.8628957029568005,
   1.0281539505106632, 5.7151, 0, 2.4349330326049707,
   -0.07115559629804835, -0.3204540692680401, -0.018492739316250284, -0.5579406533826183,
   0.02396725316414805, -0.7955864383299563, 0.0775077910177373, -1.0297490941424365,
   0.14595669277778223, -1.2570772205320804, 0.22558982319004972, -1.481154037542313,
   0.3134977164802121, -1.7036644880939973, 0.4125567546908526, -1.9224141003837036,
   0.5165301495389032, -2.1392610409446347, 0.6293054525358068, -2.35220609655692,
   2.7342, 0,
};
const std::vector<double> kFourLeggedIndependent = {  // four-legged independent
   0.605516464782765, 0.0078332915985041, 0.07519513944088706, 0.04933452958275601,
   0.11690840293825978, 0.09174455747861392, 0.16149849299811425, 0.136171235829745,
   0.20481566802088788, 0.1814939312947076, 0.24777814793325648, 0.2305681775411918,
   0.2838304109928245, 0.27994673997777825, 0.32151789703983025, 0.33048548385814125,
   0.3581457606037025, 0.38385661542480964, 0.3874671419590361, 0.43774338250207495,
   0.41836696834078524, 2.4492, 0, 0.19097806992384336,
   -0.015991719352564535, 0.026162618064164846, -0.026464099240759008, 0.04157689380082073,
   -0.034768239043068916, 0.05660053912369534, -0.04377610978184622, 0.07290818096894139,
   -0.05066299706092911, 0.08863227226464546, -0.0581325205614067, 0.10569943537794402,
   -0.06354373664989896, 0.12199027232109783, -0.06941155764394347, 0.13967216585060688,
   -0.07330122177876466, 0.1563916628733908, -0.07751758193077031, 0.1745383845560704,
   3.9015, 0,
};
const std::vector<double> kWorm16Wave = {  // worm-16 wave
   1.5553276858566996, -0.10327503060011245, -0.00018328099764927512, -0.32911405395990834,
   0.0001246902323794462, -0.49172574632149835, 0.00010974246875028329, -0.5678113864575642,
   0.0002418909699726064, -0.6968483490440602, 0.0003815274564174089, -0.9215340319788775,
   -3.833131431397769e-05, -1.0782311238098663, 0.00018115310001741512, -1.198218148897237,
   0.00023070972687885523, -1.4031622066482565, 0.0002318920810130095, -1.5553276564467404,
   0.00030246362800536797, 12.6255, 0, 0.04955122562644131,
   -0.005114030055801466, 0.000625023232374253, -0.010635499757283728, 0.0006100917943235741,
   -0.01560652999175649, 0.0006386681974461285, -0.020577619112563728, 0.0006533858424661061,
   -0.025362207183851737, 0.0006695903861394113, -0.030090367341535584, 0.0005893710544654481,
   -0.035017508954226395, 0.0006877882868931895, -0.03981592245569043, 0.0005406811560076682,
   -0.0446619033678628, 0.0005322833471136988, -0.049547008568107787, 0.0006464542012764739,
   38.2358, 0,
};
const std::vector<double> kElevenLanes = {  // eleven lanes of worm-8 two-joint-wave
   0.7103789869099343, 1.4535588595836297, 0.23049665047105178, 0.38317125991484896,
   1.067028097490926, 0.9270150133576738, 0.6738011486933867, 0.9256408262895319,
   1.1335440539987758, 0.22950293286547588, 0.2313381913680224,
};
const std::vector<double> kFinalStateOfTwoWorms = {  // final state of two worm-8s
   0.03584870288603969, 0.12104128172341985, 0.119402856154336, 0.18894169345491557,
   0.035499601566220944, 0.05753782884050983, -0.10091253411116599, -0.16630158995495617,
   0.08994633053559802, 0.1393341499692099, 0.30354023646934974, 0.45042006308665455,
   0.5366326425032725, 0.588123838757519, 0.5535987279638954, 0.5148262523663675,
   2.5470681308525718, 3.353199784830707, 1.796447692048174, 4.047121420435791,
   0.8297034256611592, 1.6099203762228362, 0.4418642226900176, 0.3114970251683517,
   -0.07506536964413058, 0.06806196953590948, 1.173622666410235, 2.6091561398740173,
   0.003207629267671995, -0.07536864001320216, -1.1935319990085813, -1.6956720655114121,
   -0.11859006680824152, 0.48499655229211075, 0.056084497946202794, -0.1259059589223602,
   0.4321789193951967, 0.863877697911116, -0.22601857045391574, 0.6892757920166962,
   -1.7568789561504328, 10.306677739467222, 0.7228539598554606, 0.5682340287445484,
   -0.05866151489284261, -0.528501462187729, -1.2935120770591735, 0.5811100959193093,
   0.3754098770337526, -0.4066918925164734, -0.03734604275958875, -0.7601561886500078,
   -1.3830297971319157, 0.6266560906451778, 0.17680907839769738, -0.7870405857206696,
   0.1932175423933755, -1.023259121417547, -1.1484330729721386, 0.5648515964500765,
   -0.08717434023432323, 6.185113304769572, 2.608067894686989, -1.7245155321221888,
   3.836320800209222, -0.20910415426711015, -4.771196415168169, 5.796797015859275,
   0.6988751750996801, 0.6959256349847643, 4.604724821028082, -3.9939520133004716,
   -4.012332939878941, 4.863008685585435, -4.24641176654226, 1.600447545258569,
   5.6479585959494685, 0.7877555852947541, -2.501469553986899, 0.042103864062548756,
   0.6169635059405515, -0.30346227260219616, 0.048413495120372865, 0.7245155725965339,
   4.878299992475498, 1.748634171754993, -1.5874358255364973, 0.26953884620242236,
   -0.18912784679246167, 0.11489344736633483,
};

const std::vector<double> kWorm8WaveInFloat = {  // worm-8 wave in float
   0.9949189584267465, -0.13823990351466076, -0.00014641240389400847, -0.23822423196770837,
   8.59407881266313e-05, -0.3196247662119118, 9.2074084030475e-05, -0.420571455232455,
   -2.11985656897786e-05, -0.5132455878887813, -3.3241130434606355e-05, -0.596777589578078,
   -3.1019766423593016e-05, -0.7034035037452376, -0.00012192341033019074, -0.7958992699776418,
   -7.450355764492087e-05, -0.8880159407301846, -0.0005697755954983303, -0.9949182110484907,
   -0.0012194921209399698, 7.0228, 0, 1.2116929384186612,
   0.09561483369056745, -7.94179435056854e-05, 0.21867795914136123, 5.1892886382822064e-05,
   0.34243092070907055, 1.550748962382334e-05, 0.467032088144951, 0.00013540119048077734,
   0.591287010113607, -5.267316769390481e-05, 0.7153254502707307, -0.00016000757638714622,
   0.8405462281443532, -0.0005116702711990148, 0.9635442716334546, -0.0007258209875341172,
   1.0869947192344345, -0.0009851277620027904, 1.211692385612912, -0.0011574374019897456,
   5.7686, 0, 0.0018334630066919788, 0.004917771920035396,
   1.8240609205786367e-06, 0.00311389005349727, -9.46488876430893e-06, 0.0020312074235391275,
   -4.2405799410845335e-06, 0.0019715134226848674, 9.982250192121063e-05, 0.0008403426428420513,
   0.00033366893877165597, 0.0007781582145972576, 0.00035869546553230766, -0.00016474625490314754,
   0.0003716904754945835, -0.0009105534004965055, 0.00039335743963205634, -0.0015891567193087042,
   0.00043604694737552546, -0.001761676333708162, 0.0005080187911490671, 26.2378,
   0,
};
const std::vector<double> kSeventeenLanesInFloat = {  // seventeen lanes of worm-8 two-joint-wave in float
   1.0304267730991552, 1.4582631310947385, 0.2615848440790199, 0.9931320900680751,
   1.0485417961042813, 0.8814750897874789, 0.6126083400077851, 0.9015328479492012,
   1.0388968661410911, 0.23394424509163705, 0.21806618441861914, 1.957181382559647,
   0.6872121480142571, 0.192087394681014, 1.5965559696918752, 0.05916408426150109,
   0.40381884278063646,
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
