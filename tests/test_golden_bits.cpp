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
   0.9833211807336848, -0.13758442561251955, 8.226214224069831e-07, -0.2440777855391767,
   1.8702635435566143e-06, -0.3202445468655969, 0.0001397017946869252, -0.42916499056879426,
   0.00032768386326855945, -0.5286100691536479, 0.00047607979897867924, -0.6077323622642667,
   0.0007053638163447508, -0.7069743980430153, 0.0012053348379061184, -0.7859086015564176,
   0.0017099868943270783, -0.8794547299502573, 0.0015642398765927587, -0.9833194445548645,
   0.0018478202836464809, 6.8903, 0, 1.2171475103630647,
   0.0989733299072737, 5.835408730283838e-05, 0.2232740239209594, 6.0040028721953636e-05,
   0.348842188166792, 0.00011183171867537741, 0.47245044143967796, 0.0001762114410430587,
   0.5967539146569671, 0.00035485394180992917, 0.720383123134102, 0.00043448277870060766,
   0.8440255268793919, 0.0005790473393270108, 0.9684070175134885, 0.00044229260350135745,
   1.093667484036531, 0.00048504201963776964, 1.2171474607516921, 0.00034751793462625257,
   5.7694, 0, 0.0029163918865278663, 0.005009141300284847,
   -1.9605611253203354e-14, 0.0034243872821378973, -8.211863112838961e-10, 0.002261615147669205,
   -1.8632048661704678e-05, 0.0014169843759832546, -2.6496409782194402e-05, 0.0007491015372906862,
   2.4230756191172736e-05, -2.0465263279256796e-05, 2.78805123730073e-05, -0.0007523960652923156,
   2.1088946809136917e-05, -0.0014283491848408048, -3.332278952718825e-05, -0.0022104698897358332,
   -0.00010083184071640811, -0.002913542528633295, -0.00012888587839896462, 26.2238,
   0,
};
const std::vector<double> kWorm8TwoJointWave = {  // worm-8 two-joint-wave
   1.277273417616098, -0.04625749705768967, -0.15749982262761383, -0.07430783763596616,
   0.11884418853951134, -0.22158957362420945, 0.3457642591156276, -0.4449269621294026,
   0.35756931482184323, -0.5550579123616574, 0.5436282563098527, -0.6110410509110085,
   0.5325476478861481, -0.6971618781103803, 0.6151690751843177, -0.7953120283956001,
   0.6872245835163187, -0.9089335185236678, 0.7379515472640653, -1.0254821808265633,
   0.7614549757903635, 4.9577, 0, 2.4698562031901963,
   -0.0757608018903333, -0.3078540557658478, -0.027572143441387698, -0.5540477383954155,
   0.015547144758525921, -0.7999493676995258, 0.07688177421686726, -1.029816827708656,
   0.14319894742114903, -1.2683579498945494, 0.22256240260317495, -1.497810836084139,
   0.30331622260226343, -1.7281086373965275, 0.4013803255859578, -1.9559500474872658,
   0.5173388207878515, -2.1727666648065838, 0.64485174479279, -2.3841887281997596,
   2.3356, 0,
};
const std::vector<double> kFourLeggedIndependent = {  // four-legged independent
   0.5834783658739038, 0.010881363792004287, 0.08012410936197886, 0.05130388514839353,
   0.1224809814629531, 0.0949492074521177, 0.16189475430146794, 0.13910492521944257,
   0.19983647992142148, 0.1869113372385262, 0.23451296071278419, 0.23574674900440395,
   0.26961087579258186, 0.28605110506924775, 0.3008358298247601, 0.3374259198825322,
   0.3285099677891119, 0.3907022346881162, 0.35345849021870557, 0.44476155935547795,
   0.3776693775811918, 2.4505, 0, 0.18221243871419582,
   -0.01613932714990185, 0.03355907377490896, -0.023055687571929953, 0.048313440979723364,
   -0.02933477291597074, 0.06332391346792393, -0.03493503484731576, 0.07860062550591199,
   -0.03984523217311671, 0.09411290536453872, -0.04405550370465608, 0.10982959960349348,
   -0.04755739391740289, 0.12571914425056754, -0.05034386993508261, 0.14174962819630949,
   -0.052409335653993215, 0.15788885728394988, -0.05374964298165402, 0.17410441896034487,
   3.8973, 0,
};
const std::vector<double> kWorm16Wave = {  // worm-16 wave
   1.5885822039431843, -0.1052519478434506, 4.0975702304973915e-05, -0.3539328493091617,
   -0.00019510894021576423, -0.5226314114045226, 2.288094476832599e-05, -0.6532546139250479,
   -7.238805875062101e-05, -0.9149375493838633, -0.00020957189824204295, -1.141117912977431,
   -0.0001076376582173392, -1.251603406235718, -7.651801408158185e-05, -1.3636291760407406,
   5.3475834579621e-05, -1.4491388852640785, 0.00011249811815265188, -1.5885821576802766,
   0.0003833860481010055, 12.6527, 0, 0.041317695372816855,
   -0.004077179080809401, 0.00046755353270508523, -0.008010469237081486, 0.00045834040196625803,
   -0.012601261968266497, 0.00037087817093679894, -0.01712407218914036, 0.00032518161188065743,
   -0.02114909779514229, 0.00033270484903056094, -0.025193229187523203, 0.0003796059800361563,
   -0.029144466280021764, 0.0004099771851685795, -0.033230060604531486, 0.0003543164050042045,
   -0.03725652156775916, 0.00033615996294005673, -0.04131597447736479, 0.00037709933258025976,
   37.9366, 0,
};
const std::vector<double> kElevenLanes = {  // eleven lanes of worm-8 two-joint-wave
   0.6267324482134183, 1.4371432373051274, 0.2653567598015938, 0.5122089822974012,
   1.0514701506161614, 0.9894284763866603, 0.4180337474349421, 0.9100724166178933,
   1.027355926037431, 0.2296880373033191, 0.10046617491154927,
};
const std::vector<double> kFinalStateOfTwoWorms = {  // final state of two worm-8s
   0.037630948899962435, 0.12029147485905295, 0.12420414320810796, 0.1986964282190372,
   0.04529696772200576, 0.07347070519331282, -0.08634010706927656, -0.14179322517438617,
   0.09835817257448257, 0.15160174852575586, 0.3159000973931816, 0.46350304696826683,
   0.5357583296415497, 0.5848620995711796, 0.5537795507174315, 0.5143805473068309,
   2.807189441915379, 3.240193610747373, 1.7590612767406821, 3.9899812080607977,
   0.8080068729146601, 1.5880205730115518, 0.37158097809731855, 0.28501829604749024,
   -0.051478190838713245, 0.11888685878267011, 1.2635159120068642, 2.6543134155791703,
   0.0434084216961582, 0.03518414657518938, -1.205243641229495, -1.6670939983616124,
   -0.5974588394866762, 0.22733437873763734, 0.055923260959224674, -0.18226561447098627,
   0.64673589519519, 0.7170839563408784, -0.18520941446401484, -0.5642730210669941,
   -1.8717979361421133, 10.180702745496783, 0.8914970781985562, 0.12021801791656023,
   -0.06063900640611395, -0.5274125188585554, -1.2931289611624979, 0.5824327783039287,
   0.37436191616157044, -0.41041157889096186, -0.045805864778314595, -0.7623225991165044,
   -1.3846102766287354, 0.6203097454874164, 0.17438992138085666, -0.7897510122045058,
   0.17983848475949404, -1.0240653092839187, -1.1239432211487417, 0.5639942531161979,
   -0.08611740080894567, 6.199892308936146, 2.539816597869703, -1.7172146641563173,
   3.838854924562436, -0.15665351788311785, -5.043753177296188, 6.121149363972749,
   0.8512735554521859, 0.48638839197780104, 4.80645996897655, -4.215280385178377,
   -4.087278655967549, 5.155588775458275, -4.657434522548923, 1.747950941802064,
   6.685325095323291, 0.8115964104519001, -2.5501953491340577, 0.04224994330004234,
   0.6002521088823406, -0.3016895826242368, 0.03994617828220883, 0.7396520157202052,
   4.9343301707460325, 2.1072741306618026, -1.2595600302516785, 0.3447486889369672,
   -0.24358476611231217, 0.11249558958666633,
};

const std::vector<double> kWorm8WaveInFloat = {  // worm-8 wave in float
   1.0004360762497677, -0.1425354321629847, 7.077936650836601e-05, -0.26729907682092846,
   -5.842546281915851e-07, -0.3414710490858114, -8.231010858717445e-05, -0.42356985666985913,
   0.00024032707177081643, -0.526799774548332, 0.00023485202288871915, -0.597009462037837,
   2.1989345392863814e-05, -0.7137044567872638, -3.180063245896813e-05, -0.8252853689826184,
   -0.00011685390854205164, -0.9074882820314664, -0.0004995167988179102, -1.0004358433937184,
   -0.0006825797613174768, 6.9081, 0, 1.2164553686724573,
   0.09848327054260131, 7.376442739330587e-05, 0.22278981733599268, 0.00040955735955342963,
   0.3463741786593185, 0.00047986063677022707, 0.47057824213968824, 0.0004595769248945256,
   0.595279491908667, 0.0006986440662533282, 0.719432059459642, 0.0007727732820368022,
   0.8444498605364497, 0.0007686378908215966, 0.9698962144938685, 0.0008118622903280817,
   1.0934485188576908, 0.0008710363249482052, 1.2164550918092112, 0.0008207213216515944,
   5.7726, 0, 0.002790660726748876, 0.005008439089187577,
   -2.5862038535610626e-05, 0.003253712677545706, -5.182813638230263e-05, 0.002125408095986825,
   -7.1077998600326e-05, 0.001241687817473247, -0.0001458222385900167, 0.00047017615093936094,
   -0.00016893694982828274, -0.0002911029528372966, -0.0002081243261844843, -0.0003420587959741539,
   -0.00024274797326078953, -0.001312117265047985, -0.00031186476475229737, -0.002072257309191805,
   -0.00037424621019838036, -0.0027555895236739403, -0.00044103703794238196, 26.201,
   0,
};
const std::vector<double> kSeventeenLanesInFloat = {  // seventeen lanes of worm-8 two-joint-wave in float
   1.131590252961483, 1.4083852136152812, 0.2798415212736987, 0.553382723563237,
   1.0527558644202182, 1.0310430953887617, 0.5033982466923642, 0.9242539636809117,
   0.9956716439640271, 0.22994851433551583, 0.1795779923120885, 1.9929868433257798,
   0.6550211635121247, 0.424764052079507, 1.6609361019791011, 0.23298106738598762,
   0.47971073396218633,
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
