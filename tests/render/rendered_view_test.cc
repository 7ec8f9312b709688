#include "render/rendered_view.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace roadcalib {
namespace {

TEST(RenderedView, VisiblePointsAreTheDistinctIndicesShownAscending) {
  RenderedView view = MakeEmptyView(4, 3);
  // -1 is an empty pixel; 7 and 0 are shown twice, out of order; 0 and the largest are kept.
  const std::int32_t shown[3][4] = {{7, -1, 3, 0}, {-1, 7, 12, -1}, {0, 5, -1, 3}};
  for (int v = 0; v < 3; ++v) {
    for (int u = 0; u < 4; ++u) view.point_index.at<std::int32_t>(v, u) = shown[v][u];
  }
  EXPECT_EQ(view.VisiblePoints(), (std::vector<std::uint32_t>{0, 3, 5, 7, 12}));
}

TEST(RenderedView, AnEmptyViewShowsNoPoints) {
  EXPECT_TRUE(MakeEmptyView(5, 2).VisiblePoints().empty());
  EXPECT_TRUE(RenderedView{}.VisiblePoints().empty());
}

}  // namespace
}  // namespace roadcalib
