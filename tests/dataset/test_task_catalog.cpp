// The task catalog: Table II's ten tasks, their names and contexts.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "showme/core/error.hpp"
#include "showme/dataset/task_catalog.hpp"

namespace showme::dataset {
namespace {

TEST(TaskCatalog, HoldsFiveTasksPerContextInTableOrder) {
  const auto& tasks = all_tasks();
  ASSERT_EQ(tasks.size(), 10U);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_EQ(tasks[i].context, i < 5 ? Context::kKitchen : Context::kWorkshop);
    EXPECT_EQ(tasks[i].number, static_cast<int>(i % 5) + 1);
  }
  EXPECT_EQ(task_info(Task::kToast).name, "toast");
  EXPECT_EQ(task_info(Task::kWeighAndBox).number, 4);
}

TEST(TaskCatalog, NamesRoundTrip) {
  std::set<std::string_view> names;
  for (const auto& info : all_tasks()) {
    EXPECT_EQ(task_from_name(info.name), info.task);
    names.insert(info.name);
  }
  EXPECT_EQ(names.size(), 10U);
}

TEST(TaskCatalog, AnUnknownNameListsTheValidOnes) {
  try {
    (void)task_from_name("juggle");
    FAIL() << "no error";
  } catch (const InvalidInputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'juggle'"), std::string::npos);
    EXPECT_NE(message.find("move_cup"), std::string::npos);
    EXPECT_NE(message.find("polish_stone"), std::string::npos);
  }
}

}  // namespace
}  // namespace showme::dataset
