#include "showme/perception/marker_sheet.hpp"

#include <cairo-pdf.h>
#include <cairo.h>
#include <fmt/format.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <system_error>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::perception {
namespace {

// Page layout, millimetres.
constexpr double kMarginMm = 12.0;
constexpr double kHeaderMm = 15.0;
constexpr double kFooterMm = 16.0;
constexpr double kGapXMm = 8.0;
constexpr double kGapYMm = 7.0;
constexpr double kTitleSize = 4.0;
constexpr double kLabelSize = 3.2;
constexpr double kTextSize = 2.6;
constexpr double kLineGap = 1.2;
constexpr double kTopMarkMm = 2.5;  // the triangle that says which edge of the marker is its top
constexpr double kCutLineOffsetMm = 0.6;
constexpr double kRulerMm = 100.0;
constexpr double kPointsPerMm = 72.0 / 25.4;
constexpr double kMmPerInch = 25.4;

struct SurfaceDeleter {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
struct ContextDeleter {
  void operator()(cairo_t* context) const { cairo_destroy(context); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

struct RectMm {
  double x, y, w, h;
};

// Text metrics do not depend on the output once hinting of metrics is off, so the layout can be
// measured once, before any page exists.
void set_unhinted_fonts(cairo_t* context) {
  cairo_font_options_t* font_options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(font_options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(font_options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(context, font_options);
  cairo_font_options_destroy(font_options);
}

void select_font(cairo_t* context, double size, bool bold) {
  cairo_select_font_face(context, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(context, size);
}

class TextMeasure {
 public:
  TextMeasure() : surface_(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1)), context_(cairo_create(surface_.get())) {
    set_unhinted_fonts(context_.get());
  }
  [[nodiscard]] double width(const std::string& text, double size, bool bold) const {
    select_font(context_.get(), size, bold);
    cairo_text_extents_t extents;
    cairo_text_extents(context_.get(), text.c_str(), &extents);
    return extents.x_advance;
  }

 private:
  Surface surface_;
  Context context_;
};

// Draws on one page in millimetres, with y down from the page's top-left corner.
class Painter {
 public:
  Painter(cairo_t* context, std::optional<double> pixels_per_mm) : context_(context), pixels_per_mm_(pixels_per_mm) {}

  // Black rectangles, filled as one path so that a PDF viewer shows no seam between neighbours.
  // On a raster every edge falls on a whole pixel: a marker is then exactly as many pixels as
  // its side gives (within the rounding of its two edges), with no grey rim to blur its corners.
  void fill_black(const std::vector<RectMm>& rects) const {
    cairo_save(context_);
    cairo_set_source_rgb(context_, 0.0, 0.0, 0.0);
    if (pixels_per_mm_) {
      const double s = *pixels_per_mm_;
      cairo_identity_matrix(context_);
      cairo_set_antialias(context_, CAIRO_ANTIALIAS_NONE);
      for (const auto& r : rects) {
        const double x0 = std::round(r.x * s);
        const double y0 = std::round(r.y * s);
        cairo_rectangle(context_, x0, y0, std::round((r.x + r.w) * s) - x0, std::round((r.y + r.h) * s) - y0);
      }
    } else {
      for (const auto& r : rects) cairo_rectangle(context_, r.x, r.y, r.w, r.h);
    }
    cairo_fill(context_);
    cairo_restore(context_);
  }

  void text(double x, double baseline, const std::string& text, double size, bool bold, double grey = 0.0) const {
    cairo_save(context_);
    select_font(context_, size, bold);
    cairo_set_source_rgb(context_, grey, grey, grey);
    cairo_move_to(context_, x, baseline);
    cairo_show_text(context_, text.c_str());
    cairo_restore(context_);
  }

  void line(double x0, double y0, double x1, double y1, double width, double grey) const {
    cairo_save(context_);
    cairo_set_source_rgb(context_, grey, grey, grey);
    cairo_set_line_width(context_, width);
    cairo_move_to(context_, x0, y0);
    cairo_line_to(context_, x1, y1);
    cairo_stroke(context_);
    cairo_restore(context_);
  }

  void dashed_rectangle(const RectMm& r, double width, double grey) const {
    cairo_save(context_);
    cairo_set_source_rgb(context_, grey, grey, grey);
    cairo_set_line_width(context_, width);
    const std::array<double, 2> dashes{1.6, 1.2};
    cairo_set_dash(context_, dashes.data(), static_cast<int>(dashes.size()), 0.0);
    cairo_rectangle(context_, r.x, r.y, r.w, r.h);
    cairo_stroke(context_);
    cairo_restore(context_);
  }

  void triangle_up(double centre_x, double bottom_y, double height, double grey) const {
    cairo_save(context_);
    cairo_set_source_rgb(context_, grey, grey, grey);
    cairo_move_to(context_, centre_x - 0.8 * height, bottom_y);
    cairo_line_to(context_, centre_x + 0.8 * height, bottom_y);
    cairo_line_to(context_, centre_x, bottom_y - height);
    cairo_close_path(context_);
    cairo_fill(context_);
    cairo_restore(context_);
  }

 private:
  cairo_t* context_;
  std::optional<double> pixels_per_mm_;
};

// ---------------------------------------------------------------------------------------------
// PNG with its resolution: OpenCV's encoder writes no pHYs chunk, so it is added after IHDR.

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0xffffffffu) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> entries{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      entries[n] = c;
    }
    return entries;
  }();
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xffu] ^ (crc >> 8);
  return crc;
}

void append_be32(std::vector<std::uint8_t>& bytes, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) bytes.push_back(static_cast<std::uint8_t>(value >> shift));
}

std::vector<std::uint8_t> png_with_resolution(const cv::Mat& image, double dpi) {
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", image, png)) throw OutputError("the PNG encoder refused the sheet");
  constexpr std::size_t kAfterHeader = 8 + 4 + 4 + 13 + 4;  // signature, then the IHDR chunk
  const auto pixels_per_metre = static_cast<std::uint32_t>(std::lround(dpi / (kMmPerInch / 1000.0)));
  std::vector<std::uint8_t> chunk;
  append_be32(chunk, 9);
  for (const char c : {'p', 'H', 'Y', 's'}) chunk.push_back(static_cast<std::uint8_t>(c));
  append_be32(chunk, pixels_per_metre);
  append_be32(chunk, pixels_per_metre);
  chunk.push_back(1);  // unit: metre
  append_be32(chunk, crc32(chunk.data() + 4, chunk.size() - 4) ^ 0xffffffffu);
  png.insert(png.begin() + static_cast<std::ptrdiff_t>(kAfterHeader), chunk.begin(), chunk.end());
  return png;
}

// A file appears complete or not at all: written beside its name, then renamed.
void replace_file(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  const auto partial = std::filesystem::path(path.string() + ".partial");
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw OutputError(fmt::format("{}: cannot write the sheet", path.string()));
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) throw OutputError(fmt::format("{}: cannot write the sheet ({})", path.string(), error.message()));
}

// ---------------------------------------------------------------------------------------------
// Pages, as one PDF or one PNG per page.

class SheetWriter {
 public:
  SheetWriter(const SheetOptions& options, const std::filesystem::path& directory, std::string stem, bool numbered)
      : options_(options), directory_(directory), stem_(std::move(stem)), numbered_(numbered) {
    if (options_.format == SheetFormat::png &&
        (!std::isfinite(options_.dpi) || options_.dpi < kMinSheetDpi || options_.dpi > kMaxSheetDpi)) {
      throw InvalidInputError(
          fmt::format("a sheet's resolution must be {} to {} dpi (got {})", kMinSheetDpi, kMaxSheetDpi, options_.dpi));
    }
    std::error_code error;
    std::filesystem::create_directories(directory_, error);
    if (error)
      throw OutputError(fmt::format("{}: cannot create the directory ({})", directory_.string(), error.message()));
  }
  SheetWriter(const SheetWriter&) = delete;
  SheetWriter& operator=(const SheetWriter&) = delete;
  ~SheetWriter() {
    if (pdf_) {
      // An unfinished PDF (an exception on the way) leaves no partial file behind.
      context_.reset();
      pdf_.reset();
      std::error_code ignored;
      std::filesystem::remove(pdf_partial(), ignored);
    }
  }

  Painter begin_page(double width_mm, double height_mm) {
    ++page_;
    if (options_.format == SheetFormat::pdf) {
      if (!pdf_) {
        pdf_.reset(cairo_pdf_surface_create(pdf_partial().c_str(), width_mm * kPointsPerMm, height_mm * kPointsPerMm));
        check_surface(pdf_.get(), pdf_path());
        cairo_pdf_surface_set_metadata(pdf_.get(), CAIRO_PDF_METADATA_TITLE, options_.title.c_str());
        cairo_pdf_surface_set_metadata(pdf_.get(), CAIRO_PDF_METADATA_CREATOR, "showme markers");
        context_.reset(cairo_create(pdf_.get()));
      } else {
        cairo_pdf_surface_set_size(pdf_.get(), width_mm * kPointsPerMm, height_mm * kPointsPerMm);
      }
      cairo_identity_matrix(context_.get());
      cairo_scale(context_.get(), kPointsPerMm, kPointsPerMm);
      set_unhinted_fonts(context_.get());
      return Painter(context_.get(), std::nullopt);
    }
    const double pixels_per_mm = options_.dpi / kMmPerInch;
    const int width = static_cast<int>(std::lround(width_mm * pixels_per_mm));
    const int height = static_cast<int>(std::lround(height_mm * pixels_per_mm));
    page_surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
    check_surface(page_surface_.get(), png_path(page_));
    context_.reset(cairo_create(page_surface_.get()));
    cairo_set_source_rgb(context_.get(), 1.0, 1.0, 1.0);
    cairo_paint(context_.get());
    cairo_scale(context_.get(), pixels_per_mm, pixels_per_mm);
    set_unhinted_fonts(context_.get());
    return Painter(context_.get(), pixels_per_mm);
  }

  void end_page() {
    if (cairo_status(context_.get()) != CAIRO_STATUS_SUCCESS) {
      throw OutputError(fmt::format("{}: drawing failed ({})", current_path().string(),
                                    cairo_status_to_string(cairo_status(context_.get()))));
    }
    if (options_.format == SheetFormat::pdf) {
      cairo_show_page(context_.get());
      return;
    }
    context_.reset();
    cairo_surface_flush(page_surface_.get());
    const cv::Mat bgra(cairo_image_surface_get_height(page_surface_.get()),
                       cairo_image_surface_get_width(page_surface_.get()), CV_8UC4,
                       cairo_image_surface_get_data(page_surface_.get()),
                       static_cast<std::size_t>(cairo_image_surface_get_stride(page_surface_.get())));
    cv::Mat grey;
    cv::cvtColor(bgra, grey, cv::COLOR_BGRA2GRAY);
    page_surface_.reset();
    const auto path = png_path(page_);
    replace_file(path, png_with_resolution(grey, options_.dpi));
    written_.push_back(path);
  }

  std::vector<std::filesystem::path> finish() {
    if (options_.format == SheetFormat::pdf) {
      context_.reset();
      cairo_surface_finish(pdf_.get());
      check_surface(pdf_.get(), pdf_path());
      pdf_.reset();
      std::error_code error;
      std::filesystem::rename(pdf_partial(), pdf_path(), error);
      if (error)
        throw OutputError(fmt::format("{}: cannot write the sheet ({})", pdf_path().string(), error.message()));
      written_.push_back(pdf_path());
    } else if (numbered_) {
      // Pages left from an earlier run with more markers would be printed with the new ones.
      std::error_code error;
      for (int stale = page_ + 1; std::filesystem::exists(png_path(stale)); ++stale) {
        if (!std::filesystem::remove(png_path(stale), error)) {
          throw OutputError(fmt::format("{}: cannot remove this page of an earlier run ({})", png_path(stale).string(),
                                        error.message()));
        }
      }
    }
    return written_;
  }

 private:
  static void check_surface(cairo_surface_t* surface, const std::filesystem::path& path) {
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
      throw OutputError(fmt::format("{}: cannot write the sheet ({})", path.string(),
                                    cairo_status_to_string(cairo_surface_status(surface))));
    }
  }
  [[nodiscard]] std::filesystem::path pdf_path() const { return directory_ / (stem_ + ".pdf"); }
  [[nodiscard]] std::string pdf_partial() const { return pdf_path().string() + ".partial"; }
  [[nodiscard]] std::filesystem::path png_path(int page) const {
    return directory_ / (numbered_ ? fmt::format("{}-{}.png", stem_, page) : stem_ + ".png");
  }
  [[nodiscard]] std::filesystem::path current_path() const {
    return options_.format == SheetFormat::pdf ? pdf_path() : png_path(page_);
  }

  SheetOptions options_;
  std::filesystem::path directory_;
  std::string stem_;
  bool numbered_;
  int page_{0};
  Surface pdf_;
  Surface page_surface_;
  Context context_;
  std::vector<std::filesystem::path> written_;
};

// ---------------------------------------------------------------------------------------------
// What every page has: a title with the printing instruction, and a ruler.

void draw_header(const Painter& painter, const std::string& title) {
  painter.text(kMarginMm, kMarginMm + kTitleSize, title, kTitleSize, true);
  painter.text(kMarginMm, kMarginMm + kTitleSize + kTextSize + 2.0,
               "Print at actual size (100 %, no fit to page): the ruler below must measure 100 mm.", kTextSize, false);
}

void draw_ruler(const Painter& painter, double page_height_mm) {
  const double x0 = kMarginMm;
  const double baseline = page_height_mm - kMarginMm - 4.0;
  constexpr double kLine = 0.2;
  painter.line(x0, baseline, x0 + kRulerMm, baseline, kLine, 0.0);
  for (int mm = 0; mm <= static_cast<int>(kRulerMm); ++mm) {
    const double length = mm % 10 == 0 ? 4.0 : (mm % 5 == 0 ? 2.5 : 1.5);
    painter.line(x0 + mm, baseline, x0 + mm, baseline - length, kLine, 0.0);
    if (mm % 10 == 0) painter.text(x0 + mm - 0.7, baseline - 5.0, fmt::format("{}", mm / 10), kTextSize, false);
  }
  painter.text(x0 + kRulerMm + 3.0, baseline, "100 mm: check with a ruler before cutting", kTextSize, false);
}

// The cells of marker `id` as black rectangles, its black square's top-left corner at (x, y).
void append_marker_cells(const cv::Ptr<cv::aruco::Dictionary>& dictionary, int id, double x, double y, double side,
                         std::vector<RectMm>& rects) {
  const int cells = dictionary->markerSize + 2;
  cv::Mat bits;
  cv::aruco::drawMarker(dictionary, id, cells, bits, 1);
  const double cell = side / cells;
  for (int row = 0; row < cells; ++row) {
    for (int column = 0; column < cells; ++column) {
      if (bits.at<std::uint8_t>(row, column) < 128) rects.push_back({x + column * cell, y + row * cell, cell, cell});
    }
  }
}

std::string millimetres(double metres) { return fmt::format("{:g}", std::round(metres * 1e4) / 10.0); }

// ---------------------------------------------------------------------------------------------
// Marker tiles: the marker with its white border, the top mark above it, its label below.

struct Tile {
  int id{0};
  double side_mm{0.0};
  std::vector<std::string> lines;  // the first in bold
  double width{0.0};
  double height{0.0};
  [[nodiscard]] double cell_mm(int marker_bits) const { return side_mm / (marker_bits + 2); }
};

constexpr double kSquareTop = kTopMarkMm + 1.5;

double label_height(std::size_t lines) {
  return lines == 0 ? 0.0 : kLabelSize + kLineGap + static_cast<double>(lines - 1) * (kTextSize + kLineGap);
}

Tile make_tile(int id, double side, std::vector<std::string> lines, int marker_bits, const TextMeasure& measure) {
  Tile tile;
  tile.id = id;
  tile.side_mm = side * 1000.0;
  tile.lines = std::move(lines);
  const double printed = tile.side_mm + 2.0 * tile.cell_mm(marker_bits) + 2.0 * kCutLineOffsetMm;
  tile.width = printed;
  for (std::size_t i = 0; i < tile.lines.size(); ++i) {
    tile.width = std::max(tile.width, measure.width(tile.lines[i], i == 0 ? kLabelSize : kTextSize, i == 0));
  }
  tile.height = kSquareTop + printed + 1.5 + label_height(tile.lines.size());
  return tile;
}

std::string placement_line(const MarkerPlacement& marker) {
  const Eigen::Vector3d p = marker.element_from_marker.position * 1000.0;
  std::string line;
  if (p.norm() > 0.05)
    line = fmt::format("centre at ({:g}, {:g}, {:g}) mm", std::round(p.x()), std::round(p.y()), std::round(p.z()));
  const Eigen::Quaterniond& q = marker.element_from_marker.orientation;
  if (q.angularDistance(Eigen::Quaterniond::Identity()) > 1e-6) {
    const Eigen::Vector3d axis_x = q * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d axis_y = q * Eigen::Vector3d::UnitY();
    line += fmt::format("{}x->({:.2f}, {:.2f}, {:.2f}) y->({:.2f}, {:.2f}, {:.2f})", line.empty() ? "" : ", ",
                        axis_x.x(), axis_x.y(), axis_x.z(), axis_y.x(), axis_y.y(), axis_y.z());
  }
  return line.empty() ? "" : line + fmt::format(" in {}'s frame", marker.element);
}

void draw_tile(const Painter& painter, const Tile& tile, double x, double y,
               const cv::Ptr<cv::aruco::Dictionary>& dictionary) {
  const double cell = tile.cell_mm(dictionary->markerSize);
  const double printed = tile.side_mm + 2.0 * cell;
  const double square_x = x + (tile.width - printed) / 2.0;
  const double square_y = y + kSquareTop + kCutLineOffsetMm;
  painter.triangle_up(square_x + printed / 2.0, y + kTopMarkMm, kTopMarkMm, 0.45);
  painter.dashed_rectangle({square_x - kCutLineOffsetMm, square_y - kCutLineOffsetMm, printed + 2.0 * kCutLineOffsetMm,
                            printed + 2.0 * kCutLineOffsetMm},
                           0.2, 0.6);
  std::vector<RectMm> cells;
  append_marker_cells(dictionary, tile.id, square_x + cell, square_y + cell, tile.side_mm, cells);
  painter.fill_black(cells);
  double baseline = square_y + printed + kCutLineOffsetMm + 1.5 + kLabelSize;
  for (std::size_t i = 0; i < tile.lines.size(); ++i) {
    painter.text(x, baseline, tile.lines[i], i == 0 ? kLabelSize : kTextSize, i == 0);
    baseline += kLineGap + kTextSize;
  }
}

}  // namespace

std::vector<std::filesystem::path> write_marker_sheets(const MarkerMap& map, const SheetOptions& options,
                                                       const std::filesystem::path& directory,
                                                       const std::string& stem) {
  map.validate();
  const auto dictionary = cv::aruco::getPredefinedDictionary(aruco_dictionary_id(map.dictionary));
  const TextMeasure measure;
  std::vector<Tile> tiles;
  for (const auto& marker : map.markers) {
    std::vector<std::string> lines{fmt::format("#{}  {}", marker.id, marker.element),
                                   fmt::format("side {} mm  ·  {}", millimetres(marker.side), map.dictionary)};
    if (auto placement = placement_line(marker); !placement.empty()) lines.push_back(std::move(placement));
    tiles.push_back(make_tile(marker.id, marker.side, std::move(lines), dictionary->markerSize, measure));
  }
  if (map.table_reference) {
    tiles.push_back(make_tile(map.table_reference->id, map.table_reference->side,
                              {fmt::format("#{}  table reference", map.table_reference->id),
                               fmt::format("side {} mm  ·  {}", millimetres(map.table_reference->side), map.dictionary),
                               "tape flat on the table, in the camera's view"},
                              dictionary->markerSize, measure));
  }
  if (tiles.empty()) throw InvalidInputError("the marker map has no marker to print");

  // Rows left to right, top to bottom, a new page when the next row does not fit.
  struct Placed {
    std::size_t tile;
    double x, y;
    int page;
  };
  const double right = kA4WidthMm - kMarginMm;
  const double top = kMarginMm + kHeaderMm;
  const double bottom = kA4HeightMm - kMarginMm - kFooterMm;
  std::vector<Placed> placed;
  int page = 0;
  double x = kMarginMm;
  double y = top;
  double row_height = 0.0;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const Tile& tile = tiles[i];
    if (tile.width > right - kMarginMm || tile.height > bottom - top) {
      throw InvalidInputError(
          fmt::format("marker {} ({} mm) does not fit on an A4 page", tile.id, millimetres(tile.side_mm / 1000.0)));
    }
    if (x + tile.width > right) {
      x = kMarginMm;
      y += row_height + kGapYMm;
      row_height = 0.0;
    }
    if (y + tile.height > bottom) {
      ++page;
      x = kMarginMm;
      y = top;
      row_height = 0.0;
    }
    placed.push_back({i, x, y, page});
    x += tile.width + kGapXMm;
    row_height = std::max(row_height, tile.height);
  }

  const int pages = page + 1;
  SheetWriter writer(options, directory, stem, true);
  for (int p = 0; p < pages; ++p) {
    const Painter painter = writer.begin_page(kA4WidthMm, kA4HeightMm);
    draw_header(painter, fmt::format("showme markers{}{}  ·  page {} of {}", options.title.empty() ? "" : "  ·  ",
                                     options.title, p + 1, pages));
    painter.text(kMarginMm, kMarginMm + kTitleSize + 2.0 * (kTextSize + 2.0), kObjectFrameNote, kTextSize, false);
    for (const auto& item : placed) {
      if (item.page == p) draw_tile(painter, tiles[item.tile], item.x, item.y, dictionary);
    }
    draw_ruler(painter, kA4HeightMm);
    writer.end_page();
  }
  return writer.finish();
}

std::filesystem::path write_board_sheet(const CharucoBoardDescription& board, const SheetOptions& options,
                                        const std::filesystem::path& directory, const std::string& stem) {
  const auto charuco = board.make_board();
  const double board_width = board.width() * 1000.0;
  const double board_height = board.height() * 1000.0;
  constexpr double kLabelMm = 12.0;
  const auto fits = [&](double page_width, double page_height) {
    return board_width <= page_width - 2.0 * kMarginMm &&
           board_height <= page_height - 2.0 * kMarginMm - kHeaderMm - kFooterMm - kLabelMm;
  };
  double page_width = kA4WidthMm;
  double page_height = kA4HeightMm;
  if (!fits(page_width, page_height)) {
    std::swap(page_width, page_height);
    if (!fits(page_width, page_height)) {
      throw InvalidInputError(fmt::format("the {}x{} ChArUco board ({} x {} mm) does not fit on an A4 page",
                                          board.squares_x, board.squares_y, board_width, board_height));
    }
  }

  SheetWriter writer(options, directory, stem, false);
  const Painter painter = writer.begin_page(page_width, page_height);
  draw_header(painter,
              fmt::format("showme ChArUco calibration board{}{}", options.title.empty() ? "" : "  ·  ", options.title));
  const double x0 = (page_width - board_width) / 2.0;
  const double y0 = kMarginMm + kHeaderMm;

  // Black squares are those without a marker: taken from OpenCV's board itself, so the print
  // is the board the detector expects whatever its convention for the first square.
  const double square = board.square_length * 1000.0;
  std::vector<bool> has_marker(static_cast<std::size_t>(board.squares_x * board.squares_y), false);
  std::vector<RectMm> black;
  for (std::size_t i = 0; i < charuco->objPoints.size(); ++i) {
    const auto& corners = charuco->objPoints[i];
    const double centre_x = 0.5 * (corners[0].x + corners[2].x) * 1000.0;
    const double centre_y = 0.5 * (corners[0].y + corners[2].y) * 1000.0;
    const int column = static_cast<int>(centre_x / square);
    const int row = static_cast<int>(centre_y / square);
    has_marker[static_cast<std::size_t>(row * board.squares_x + column)] = true;
    append_marker_cells(charuco->dictionary, charuco->ids[i], x0 + std::min(corners[0].x, corners[2].x) * 1000.0,
                        y0 + std::min(corners[0].y, corners[2].y) * 1000.0, board.marker_length * 1000.0, black);
  }
  for (int row = 0; row < board.squares_y; ++row) {
    for (int column = 0; column < board.squares_x; ++column) {
      if (!has_marker[static_cast<std::size_t>(row * board.squares_x + column)]) {
        black.push_back({x0 + column * square, y0 + row * square, square, square});
      }
    }
  }
  painter.fill_black(black);

  double baseline = y0 + board_height + 2.0 + kLabelSize;
  painter.text(x0, baseline,
               fmt::format("{} x {} squares of {} mm, markers {} mm, {}", board.squares_x, board.squares_y,
                           millimetres(board.square_length), millimetres(board.marker_length), board.dictionary),
               kLabelSize, true);
  baseline += kLineGap + kTextSize;
  painter.text(x0, baseline,
               "Keep it flat: glue it on a rigid board. showme calibrate --board board.yaml reads this layout.",
               kTextSize, false);
  draw_ruler(painter, page_height);
  writer.end_page();
  return writer.finish().front();
}

}  // namespace showme::perception
