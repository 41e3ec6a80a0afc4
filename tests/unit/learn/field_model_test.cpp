// FieldModel: loading a model and its card, inference on an observation, and the clear errors
// for a missing or corrupt file, a card that does not fit the observation, and bad input.
#include <fstream>
#include <sstream>

#include "learn_test_support.hpp"
#include "orfield/learn/field_model.hpp"

namespace orfield::learn {
namespace {

class FieldModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(writeUntrainedModel(test::tinySpec(), test::tinyGrid(), weights(), 3).isOk());
  }
  std::filesystem::path weights() const { return dir_.path / "tiny.pt"; }
  test::TempDir dir_{"orfield_field_model"};
};

TEST_F(FieldModelTest, LoadsWithItsCard) {
  auto m = FieldModel::load(weights());
  ASSERT_TRUE(m) << m.status().toString();
  EXPECT_EQ(m->card().rows, 32);
  EXPECT_EQ(m->card().network.base_channels, 8);
  EXPECT_EQ(m->card().parameters, parameterCount(test::tinySpec()));
}

TEST_F(FieldModelTest, GivesAUnitFieldOnTheObservationGrid) {
  auto m = FieldModel::load(weights());
  ASSERT_TRUE(m);
  const core::Observation obs = test::roadObservation(test::tinyGrid());
  auto f = m->predictField(obs, 1);
  ASSERT_TRUE(f) << f.status().toString();
  EXPECT_EQ(f->geometry(), obs.geometry);
  for (const auto& v : f->vectors().values()) EXPECT_NEAR(v.norm(), 1.f, 1e-4);
}

TEST_F(FieldModelTest, SameInputGivesTheSameOutputTwice) {
  auto m = FieldModel::load(weights());
  ASSERT_TRUE(m);
  auto in = m->inputOf(test::roadObservation(test::tinyGrid()));
  ASSERT_TRUE(in);
  auto a = m->predictOffset(*in, 1);
  auto b = m->predictOffset(*in, 2);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), b->size());
  for (std::size_t k = 0; k < a->size(); ++k) EXPECT_NEAR((*a)[k], (*b)[k], 1e-5);
}

TEST_F(FieldModelTest, MissingWeightsNameTheFile) {
  auto m = FieldModel::load(dir_.path / "nope.pt");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.status().code(), core::StatusCode::kNotFound);
  EXPECT_NE(m.status().message().find("nope.pt"), std::string::npos);
}

TEST_F(FieldModelTest, CorruptWeightsAreAParseErrorNotACrash) {
  std::ofstream(weights(), std::ios::binary | std::ios::trunc) << "not a torch archive";
  auto m = FieldModel::load(weights());
  ASSERT_FALSE(m);
  EXPECT_EQ(m.status().code(), core::StatusCode::kParseError);
  EXPECT_NE(m.status().message().find("tiny.pt"), std::string::npos);
}

TEST_F(FieldModelTest, WeightsOfAnotherNetworkAreRefused) {
  NetworkSpec other = test::tinySpec();
  other.base_channels = 12;
  ASSERT_TRUE(writeUntrainedModel(other, test::tinyGrid(), dir_.path / "other.pt", 1).isOk());
  std::filesystem::copy_file(dir_.path / "other.pt", weights(),
                             std::filesystem::copy_options::overwrite_existing);
  auto m = FieldModel::load(weights());
  ASSERT_FALSE(m);
  EXPECT_NE(m.status().message().find("base 8"), std::string::npos) << m.status().message();
}

TEST_F(FieldModelTest, CorruptCardIsAParseErrorNamingIt) {
  std::ofstream(ModelCard::cardPathFor(weights()), std::ios::trunc) << "{\"format\": 3";
  auto m = FieldModel::load(weights());
  ASSERT_FALSE(m);
  EXPECT_EQ(m.status().code(), core::StatusCode::kParseError);
  EXPECT_NE(m.status().message().find("tiny.json"), std::string::npos);
}

// fuzz_model_card: a float where an integer belongs (depth 4e30) was a float-to-int conversion
// (undefined behaviour); it is a parse error naming the key.
TEST_F(FieldModelTest, AnIntegerFieldHoldingAHugeOrFractionalNumberIsAParseErrorNamingTheKey) {
  auto card = ModelCard::read(ModelCard::cardPathFor(weights()));
  ASSERT_TRUE(card) << card.status().message();
  for (const char* depth : {"4e30", "3999999999999999999999999999999", "2.5", "-9999999999"}) {
    std::ifstream in(ModelCard::cardPathFor(weights()));
    std::stringstream text;
    text << in.rdbuf();
    in.close();
    std::string json = text.str();
    const auto at = json.find("\"depth\": ");
    ASSERT_NE(at, std::string::npos) << json;
    const auto end = json.find_first_of(",}", at);
    json.replace(at, end - at, std::string("\"depth\": ") + depth);
    const auto file = ModelCard::cardPathFor(weights()).parent_path() / "huge.json";
    std::ofstream(file, std::ios::trunc) << json;
    auto bad = ModelCard::read(file);
    ASSERT_FALSE(bad) << depth;
    EXPECT_EQ(bad.status().code(), core::StatusCode::kParseError) << depth;
    EXPECT_NE(bad.status().message().find("'depth'"), std::string::npos) << bad.status().message();
  }
}

TEST_F(FieldModelTest, AnotherGridIsRefusedNamingBoth) {
  auto m = FieldModel::load(weights());
  ASSERT_TRUE(m);
  const core::Observation obs = test::roadObservation(core::GridGeometry::centred(0.5, 40, 32));
  auto f = m->predictField(obs, 1);
  ASSERT_FALSE(f);
  EXPECT_NE(f.status().message().find("32 x 32"), std::string::npos) << f.status().message();
  EXPECT_NE(f.status().message().find("40 x 32"), std::string::npos) << f.status().message();
}

TEST_F(FieldModelTest, AMissingInputChannelIsNamed) {
  auto m = FieldModel::load(weights());
  ASSERT_TRUE(m);
  core::Observation obs = test::roadObservation(test::tinyGrid());
  obs.distance_map.reset();
  auto f = m->predictField(obs, 1);
  ASSERT_FALSE(f);
  EXPECT_NE(f.status().message().find("distance map"), std::string::npos);
}

TEST_F(FieldModelTest, NaNInputIsRefusedWithItsChannelAndCell) {
  auto m = FieldModel::load(weights());
  ASSERT_TRUE(m);
  core::Observation obs = test::roadObservation(test::tinyGrid());
  obs.bev.at(3, 4)[1] = std::nanf("");
  auto f = m->predictField(obs, 1);
  ASSERT_FALSE(f);
  EXPECT_EQ(f.status().code(), core::StatusCode::kInvalidArgument);
  EXPECT_NE(f.status().message().find("BEV height at cell (3, 4)"), std::string::npos)
      << f.status().message();
}

TEST_F(FieldModelTest, ABadThreadCountIsRefused) {
  auto m = FieldModel::load(weights());
  ASSERT_TRUE(m);
  auto in = m->inputOf(test::roadObservation(test::tinyGrid()));
  ASSERT_TRUE(in);
  EXPECT_FALSE(m->predictOffset(*in, 0));
  EXPECT_FALSE(m->predictOffset(std::vector<float>(10, 0.f), 1));
}

// A card that names its training curve: the input is rebuilt from the route window, so a stale or
// wrong initial field in the observation does not reach the network; the old card format (no
// curve) still reads the observation's own field.
TEST_F(FieldModelTest, ACardWithACurveRebuildsTheInitialFieldFromTheRouteWindow) {
  auto card = ModelCard::read(ModelCard::cardPathFor(weights()));
  ASSERT_TRUE(card);
  card->curve = "piecewise_cubic";
  ASSERT_TRUE(card->write(ModelCard::cardPathFor(weights())).isOk());
  auto m = FieldModel::load(weights());
  ASSERT_TRUE(m) << m.status().toString();
  EXPECT_EQ(m->card().curve, "piecewise_cubic");
  core::Observation obs = test::roadObservation(test::tinyGrid());
  obs.route_window.points = {{-2.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}};  // along +x, as the field
  auto a = m->inputOf(obs);
  obs.initial_field = core::OrField::uniform(obs.geometry, {0.f, -1.f});  // wrong on purpose
  auto b = m->inputOf(obs);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), b->size());
  const std::size_t n = obs.geometry.cellCount();
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_NEAR((*a)[3 * n + k], (*b)[3 * n + k], 1e-6);
    ASSERT_NEAR((*b)[3 * n + k], 1.f, 1e-4) << "cell " << k;  // the route's tangent, +x
  }
  auto f = m->predictField(obs, 1);
  ASSERT_TRUE(f) << f.status().toString();
}

TEST_F(FieldModelTest, AnUnknownCurveInTheCardIsAParseErrorNamingIt) {
  const auto card_file = ModelCard::cardPathFor(weights());
  auto card = ModelCard::read(card_file);
  ASSERT_TRUE(card);
  card->curve = "spline9";
  ASSERT_TRUE(card->write(card_file).isOk());
  auto m = FieldModel::load(weights());
  ASSERT_FALSE(m);
  EXPECT_NE(m.status().message().find("spline9"), std::string::npos) << m.status().message();
  EXPECT_NE(m.status().message().find(card_file.filename().string()), std::string::npos);
}

}  // namespace
}  // namespace orfield::learn
