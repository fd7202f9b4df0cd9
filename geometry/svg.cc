// SVG output.
#include "geometry/svg.h"

#include <cstdio>

namespace hpn::geometry {
namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}
}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n') out += c;
    }
  }
  return out;
}

Svg::Svg(const Box2& view, double pixels_per_metre) : view_(view), scale_(pixels_per_metre) {}

std::string Svg::xy(const Vec2& p) const {
  return num((p.x() - view_.lo.x()) * scale_) + "," + num((view_.hi.y() - p.y()) * scale_);
}

static std::string style_attr(const Style& s, double scale) {
  std::string a = " fill=\"" + xml_escape(s.fill) + "\" stroke=\"" + xml_escape(s.stroke) +
                  "\" stroke-width=\"" + num(s.stroke_width * scale) + "\"";
  if (s.opacity < 1) a += " opacity=\"" + num(s.opacity) + "\"";
  if (s.dashed) a += " stroke-dasharray=\"" + num(4 * s.stroke_width * scale) + "\"";
  return a;
}

void Svg::polygon(const Polygon2& p, const Style& s) {
  std::string pts;
  for (const auto& v : p.pts) pts += (pts.empty() ? "" : " ") + xy(v);
  items_.push_back("<polygon points=\"" + pts + "\"" + style_attr(s, scale_) + "/>");
}

void Svg::circle(const Vec2& centre, double radius, const Style& s) {
  std::string c = xy(centre);
  size_t comma = c.find(',');
  items_.push_back("<circle cx=\"" + c.substr(0, comma) + "\" cy=\"" + c.substr(comma + 1) + "\" r=\"" +
                   num(radius * scale_) + "\"" + style_attr(s, scale_) + "/>");
}

void Svg::region(const Region& r, const Style& s) {
  for (const auto& c : r.components()) {
    std::string d;
    auto ring = [&](const Polygon2& p) {
      for (size_t i = 0; i < p.pts.size(); ++i) d += (i ? " L" : " M") + xy(p.pts[i]);
      d += " Z";
    };
    ring(c.outer);
    for (const auto& h : c.holes) ring(h);
    items_.push_back("<path d=\"" + d.substr(1) + "\" fill-rule=\"evenodd\"" + style_attr(s, scale_) + "/>");
  }
}

void Svg::path(const Path2& p, const Style& s) {
  std::string pts;
  for (const auto& pose : p.poses) pts += (pts.empty() ? "" : " ") + xy(pose.position());
  items_.push_back("<polyline points=\"" + pts + "\"" + style_attr(s, scale_) + "/>");
}

void Svg::label(const Vec2& at, const std::string& text, double size, const std::string& color) {
  items_.push_back("<text x=\"" + num((at.x() - view_.lo.x()) * scale_) + "\" y=\"" +
                   num((view_.hi.y() - at.y()) * scale_) + "\" font-family=\"sans-serif\" font-size=\"" +
                   num(size * scale_) + "\" text-anchor=\"middle\" dominant-baseline=\"middle\" fill=\"" +
                   xml_escape(color) + "\">" + xml_escape(text) + "</text>");
}

void Svg::title(const std::string& text) { title_ = text; }

std::string Svg::str() const {
  double w = (view_.hi.x() - view_.lo.x()) * scale_, h = (view_.hi.y() - view_.lo.y()) * scale_;
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
      num(w) + "\" height=\"" + num(h) + "\" viewBox=\"0 0 " + num(w) + " " + num(h) + "\">\n";
  if (!title_.empty()) out += "<title>" + xml_escape(title_) + "</title>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const auto& i : items_) out += i + "\n";
  return out + "</svg>\n";
}

}  // namespace hpn::geometry
