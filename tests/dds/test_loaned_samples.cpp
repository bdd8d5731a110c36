// Loaned batches, in one process: the loan goes back to the reader when the batch goes out of
// scope, also when a conversion fails or throws, and typed topics refuse a reader of another type.
//
// How a returned loan shows: Cyclone keeps one loan buffer per reader and lends it again on the
// next take once it is back; while it is out, a take gets a buffer of its own instead.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <type_traits>

#include "showme/core/error.hpp"
#include "showme/dds/detail/loaned_samples.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"

namespace showme::testing {
namespace {

// No other test uses this domain; tests of this file run at once in several processes, each on
// topics named after its test.
constexpr dds_domainid_t kDomain = 127;
constexpr std::size_t kBatch = dds::Reader<JointState>::kBatch;
using Batch = dds::detail::LoanedSamples<showme_v2_JointState, kBatch>;

// A topic can only be read and written as its own type.
static_assert(
    std::is_constructible_v<dds::Reader<SceneGraph>, const dds::Participant&, decltype(dds::topics::kSceneGraphs)>);
static_assert(
    !std::is_constructible_v<dds::Reader<TaskPlan>, const dds::Participant&, decltype(dds::topics::kSceneGraphs)>);
static_assert(!std::is_constructible_v<dds::Writer<JointState>, const dds::Participant&,
                                       decltype(dds::topics::kTrajectoryResults)>);
static_assert(!std::is_copy_constructible_v<Batch> && std::is_nothrow_move_constructible_v<Batch>);

class LoanedSamplesTest : public ::testing::Test {
 protected:
  LoanedSamplesTest()
      : name_("showme/v2/test/loans/" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())),
        participant_(kDomain),
        writer_(participant_, topic()),
        reader_(participant_, topic()) {}

  [[nodiscard]] dds::Topic<JointState> topic() const { return {name_, dds::QosProfile::kCommand}; }

  void write(int count) {
    for (int i = 0; i < count; ++i) {
      writer_.write(JointState{
          .robot = "panda", .time_s = 0.01 * i, .names = {}, .positions = {}, .velocities = {}, .gripper_width = 0.0});
    }
  }

  // The buffer the reader lends next, for a single sample written now and taken at once.
  [[nodiscard]] const void* next_buffer() {
    write(1);
    const auto batch = Batch::take(reader_.handle(), "take one");
    EXPECT_EQ(batch.size(), 1u);
    return batch.empty() ? nullptr : &batch[0].data;
  }

  std::string name_;
  dds::Participant participant_;
  dds::Writer<JointState> writer_;
  dds::Reader<JointState> reader_;
};

TEST_F(LoanedSamplesTest, GivesEverySampleWithItsInfo) {
  write(3);
  const auto batch = Batch::take(reader_.handle(), "take three");
  ASSERT_EQ(batch.size(), 3u);
  double time_s = 0.0;
  for (const auto sample : batch) {
    EXPECT_TRUE(sample.info.valid_data);
    EXPECT_STREQ(sample.data.robot, "panda");
    EXPECT_DOUBLE_EQ(sample.data.time_s, time_s);
    time_s += 0.01;
  }
}

TEST_F(LoanedSamplesTest, LoanIsReturnedWhenTheBatchGoesOutOfScope) {
  const void* lent = next_buffer();
  ASSERT_NE(lent, nullptr);
  EXPECT_EQ(next_buffer(), lent) << "the reader lent another buffer: the first loan was not returned";
}

TEST_F(LoanedSamplesTest, ABatchStillHeldKeepsItsLoan) {
  write(1);
  const auto held = Batch::take(reader_.handle(), "take and hold");
  ASSERT_EQ(held.size(), 1u);
  EXPECT_NE(next_buffer(), &held[0].data) << "the reader lent a buffer that is still on loan";
}

TEST_F(LoanedSamplesTest, MovingABatchMovesItsLoan) {
  const void* lent = next_buffer();
  write(2);
  {
    auto first = Batch::take(reader_.handle(), "take two");
    ASSERT_EQ(first.size(), 2u);
    const Batch second(std::move(first));
    EXPECT_TRUE(first.empty());  // NOLINT(bugprone-use-after-move): a moved-from batch is empty
    EXPECT_EQ(second.size(), 2u);
    EXPECT_EQ(&second[0].data, lent);
  }
  EXPECT_EQ(next_buffer(), lent) << "the moved loan was not returned";
}

TEST_F(LoanedSamplesTest, LoanIsReturnedWhenAConversionFails) {
  const void* lent = next_buffer();
  write(3);
  int dropped = 0;
  const auto times = dds::detail::take_converted<showme_v2_JointState, kBatch>(
      reader_.handle(), "take three",
      [](const showme_v2_JointState& sample, const dds_sample_info_t& /*info*/) {
        if (sample.time_s > 0.005 && sample.time_s < 0.015) throw InvalidInputError("the second sample is refused");
        return sample.time_s;
      },
      [&](const Error& error) {
        EXPECT_STREQ(error.what(), "the second sample is refused");
        ++dropped;
      });
  ASSERT_EQ(times.size(), 2u);
  EXPECT_DOUBLE_EQ(times[1], 0.02) << "the sample after the refused one was lost";
  EXPECT_EQ(dropped, 1);
  EXPECT_EQ(next_buffer(), lent) << "the loan of a batch with a refused sample was not returned";
}

TEST_F(LoanedSamplesTest, LoanIsReturnedWhenAConversionThrows) {
  const auto take_throwing = [this](auto error) {
    return dds::detail::take_converted<showme_v2_JointState, kBatch>(
        reader_.handle(), "take", [&](const showme_v2_JointState&, const dds_sample_info_t&) -> int { throw error; });
  };
  const void* lent = next_buffer();
  write(2);
  EXPECT_THROW((void)take_throwing(std::runtime_error("no")), std::runtime_error);
  EXPECT_EQ(next_buffer(), lent) << "an exception out of the conversion kept the loan";
  write(1);
  EXPECT_THROW((void)take_throwing(InvalidInputError("no")), InvalidInputError)
      << "a conversion without a drop handler lets its error through";
  EXPECT_EQ(next_buffer(), lent);
}

TEST_F(LoanedSamplesTest, ReaderReturnsItsLoans) {
  const void* lent = next_buffer();
  write(2);
  EXPECT_EQ(reader_.take().size(), 2u);
  EXPECT_EQ(next_buffer(), lent) << "Reader::take kept its loan";
}

TEST_F(LoanedSamplesTest, TakeAllTakesBatchesUntilTheReaderIsEmpty) {
  const int count = 2 * static_cast<int>(kBatch) + 5;
  write(count);
  const auto states = reader_.take_all();
  ASSERT_EQ(states.size(), static_cast<std::size_t>(count));
  EXPECT_DOUBLE_EQ(states.back().time_s, 0.01 * (count - 1));
  EXPECT_TRUE(reader_.take().empty());
}

}  // namespace
}  // namespace showme::testing
