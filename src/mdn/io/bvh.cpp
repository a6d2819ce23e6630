#include "mdn/io/bvh.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <istream>
#include <sstream>

#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/number_format.hpp"

namespace mdn {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string printable(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) ? '?' : c;
  if (s.size() > 40) out += "...";
  return out;
}

// Parses a double the way BVH writers produce them (leading '+' allowed). Returns false unless the
// whole token is a number.
bool parse_double(std::string_view tok, double& out) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  auto res = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return res.ec == std::errc() && res.ptr == tok.data() + tok.size();
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  // Next whitespace-separated token ("" at the end of the text).
  std::string_view next() {
    skip_space();
    size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  std::string_view peek() {
    size_t p = pos_;
    long l = line_;
    auto t = next();
    pos_ = p;
    line_ = l;
    return t;
  }
  // Remaining text on the current line, trimmed.
  std::string rest_of_line() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    std::string_view s = text_.substr(start, pos_ - start);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return std::string(s);
  }
  double number(const char* what) {
    auto tok = next();
    double v;
    if (tok.empty()) fail(std::string("file ends where ") + what + " was expected");
    if (!parse_double(tok, v)) fail(std::string("expected ") + what + ", found '" + printable(tok) + "'");
    if (!std::isfinite(v)) fail(std::string("non-finite ") + what + " '" + printable(tok) + "'");
    return v;
  }
  void expect(std::string_view keyword) {
    auto tok = next();
    if (lower(tok) != lower(keyword))
      fail("expected '" + std::string(keyword) + "', found " + (tok.empty() ? std::string("the end of the file") : "'" + printable(tok) + "'"));
  }
  // Skip to the start of the next line.
  void next_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(name_, line_, what); }
  long line() const { return line_; }
  size_t pos() const { return pos_; }
  std::string_view text() const { return text_; }

 private:
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view text_;
  const std::string& name_;
  size_t pos_ = 0;
  long line_ = 1;
};

struct Hierarchy {
  std::vector<Joint> joints;
  std::vector<EndSite> end_sites;
};

Hierarchy parse_hierarchy(Lexer& lx, const ReadLimits& limits) {
  Hierarchy h;
  lx.expect("HIERARCHY");
  auto root = lx.next();
  if (lower(root) != "root")
    lx.fail("expected 'ROOT', found " + (root.empty() ? std::string("the end of the file") : "'" + printable(root) + "'"));
  // Iterative descent: `open` holds the joint index of each unclosed brace (-2 for an End Site).
  std::vector<int> open;
  long channels_total = 0;
  auto start_joint = [&](int parent) {
    std::string name = lx.rest_of_line();
    bool brace_inline = false;
    if (!name.empty() && name.back() == '{') {
      name.pop_back();
      while (!name.empty() && is_space(name.back())) name.pop_back();
      brace_inline = true;
    }
    if (name.empty()) lx.fail("joint without a name");
    if (static_cast<int>(h.joints.size()) >= limits.max_joints)
      lx.fail("more than " + std::to_string(limits.max_joints) + " joints (the limit; raise it with --max-joints)");
    Joint j;
    j.name = name;
    j.parent = parent;
    h.joints.push_back(j);
    if (!brace_inline) lx.expect("{");
    open.push_back(static_cast<int>(h.joints.size()) - 1);
  };
  start_joint(-1);
  while (!open.empty()) {
    auto tok = lx.next();
    const std::string kw = lower(tok);
    if (tok.empty()) lx.fail("file ends inside the hierarchy (a '}' is missing)");
    const int cur = open.back();
    if (kw == "}") {
      open.pop_back();
    } else if (kw == "offset") {
      Vec3 o;
      o.x() = lx.number("an OFFSET value");
      o.y() = lx.number("an OFFSET value");
      o.z() = lx.number("an OFFSET value");
      if (cur == -2)
        h.end_sites.back().offset = o;
      else
        h.joints[cur].offset = o;
    } else if (kw == "channels") {
      if (cur == -2) lx.fail("an End Site cannot have CHANNELS");
      auto ntok = lx.next();
      int n = -1;
      auto r = std::from_chars(ntok.data(), ntok.data() + ntok.size(), n);
      if (r.ec != std::errc() || r.ptr != ntok.data() + ntok.size() || n < 0 || n > 6)
        lx.fail("expected a channel count from 0 to 6, found '" + printable(ntok) + "'");
      auto& chans = h.joints[cur].channels;
      if (!chans.empty()) lx.fail("joint '" + h.joints[cur].name + "' has a second CHANNELS line");
      for (int i = 0; i < n; ++i) {
        auto ct = lx.next();
        auto c = parse_channel(std::string(ct));
        if (!c) lx.fail("expected a channel name (Xposition ... Zrotation), found '" + printable(ct) + "'");
        if (std::find(chans.begin(), chans.end(), *c) != chans.end())
          lx.fail("joint '" + h.joints[cur].name + "' lists channel " + channel_name(*c) + " twice");
        chans.push_back(*c);
      }
      channels_total += n;
      if (channels_total > limits.max_channels)
        lx.fail("more than " + std::to_string(limits.max_channels) + " channels (the limit)");
    } else if (kw == "joint") {
      if (cur == -2) lx.fail("an End Site cannot have child joints");
      start_joint(cur);
    } else if (kw == "end") {
      if (cur == -2) lx.fail("End Site inside an End Site");
      std::string rest = lx.rest_of_line();  // "Site", possibly a name, possibly "{"
      if (rest.empty() || rest.back() != '{') lx.expect("{");
      EndSite e;
      e.parent = cur;
      h.end_sites.push_back(e);
      open.push_back(-2);
    } else if (kw == "root") {
      lx.fail("a second ROOT: files with several skeletons are not supported");
    } else if (kw == "motion") {
      lx.fail("MOTION inside the hierarchy (a '}' is missing)");
    } else {
      lx.fail("unexpected '" + printable(tok) + "' in the hierarchy");
    }
  }
  return h;
}

// The values of one motion line, data[p, eol), into `row`; with `keep`, each token's place
// (offset `text_base` into the text `keep` will hold). Returns the number of values.
int parse_motion_line(std::string_view data, size_t p, size_t eol, const Skeleton& skeleton, bool allow_nonfinite, const std::string& name,
                      long line, int64_t frame, double* row, BvhSource* keep, size_t text_base) {
  const int C = skeleton.num_channels();
  int count = 0;
  size_t q = p;
  while (q < eol) {
    while (q < eol && is_space(data[q])) ++q;
    if (q >= eol) break;
    size_t start = q;
    while (q < eol && !is_space(data[q])) ++q;
    std::string_view tok = data.substr(start, q - start);
    if (count >= C)
      throw InputError(name, line, "motion line has more than the " + std::to_string(C) + " values the CHANNELS declare");
    double v;
    if (!parse_double(tok, v)) throw InputError(name, line, "expected a number, found '" + printable(tok) + "'");
    if (!std::isfinite(v) && !allow_nonfinite) {
      int j = 0;
      while (j + 1 < skeleton.num_joints() && skeleton.channel_offset(j + 1) <= count) ++j;
      throw InputError(name, line, "non-finite value '" + printable(tok) + "' in frame " + std::to_string(frame) +
                                       ", channel " + skeleton.joint(j).name + "." +
                                       channel_name(skeleton.joint(j).channels[count - skeleton.channel_offset(j)]) +
                                       " (use --fill to treat it as missing)");
    }
    if (keep) {
      if (tok.size() > 65535) throw InputError(name, line, "a value of more than 65535 characters");
      keep->token_start.push_back(static_cast<uint32_t>(text_base + start));
      keep->token_length.push_back(static_cast<uint16_t>(tok.size()));
    }
    row[count] = v;
    ++count;
  }
  return count;
}

}  // namespace

void joint_pose_from_channels(const Skeleton& skeleton, int j, const double* v, Quat& rotation, Vec3& translation) {
  const Joint& jt = skeleton.joint(j);
  translation = jt.offset;
  rotation = Quat::Identity();
  const int base = skeleton.channel_offset(j);
  for (size_t i = 0; i < jt.channels.size(); ++i) {
    const Channel c = jt.channels[i];
    const double x = v[base + i];
    if (is_rotation(c))
      rotation = rotation * axis_quat(static_cast<Axis>(channel_axis(c)), x * kDeg);
    else
      translation[channel_axis(c)] = x;
  }
  rotation.normalize();
}

Motion parse_bvh(std::string_view text, const std::string& name, const BvhReadOptions& options,
                 std::vector<std::string>* warnings) {
  const ReadLimits& limits = options.limits;
  if (text.size() > limits.max_file_bytes) throw InputError(name, "file is over the size limit");
  Lexer lx(text, name);
  Hierarchy h = parse_hierarchy(lx, limits);

  lx.expect("MOTION");
  // "Frames:" (possibly "Frames :" or "Frames:N")
  long frames_line = 0;
  int64_t declared = -1;
  {
    auto tok = lx.next();
    frames_line = lx.line();
    std::string t = lower(tok);
    std::string_view num;
    std::string_view tokv = tok;
    if (t.rfind("frames:", 0) == 0 && t.size() > 7) {
      num = tokv.substr(7);
    } else if (t == "frames:") {
      num = lx.next();
    } else if (t == "frames") {
      lx.expect(":");
      num = lx.next();
    } else {
      lx.fail("expected 'Frames:', found '" + printable(tok) + "'");
    }
    double d;
    if (!parse_double(num, d) || d != std::floor(d) || d < 0)
      lx.fail("expected a frame count after 'Frames:', found '" + printable(num) + "'");
    if (d > static_cast<double>(limits.max_frames))
      lx.fail("Frames: " + std::string(num) + " is over the limit of " + std::to_string(limits.max_frames) + " frames");
    declared = static_cast<int64_t>(d);
  }
  std::string frame_time_text;
  double frame_time = 0;
  {
    lx.expect("Frame");
    auto tok = lx.next();
    std::string t = lower(tok);
    std::string_view num;
    std::string_view tokv = tok;
    if (t.rfind("time:", 0) == 0 && t.size() > 5)
      num = tokv.substr(5);
    else if (t == "time:")
      num = lx.next();
    else
      lx.fail("expected 'Time:', found '" + printable(tok) + "'");
    if (!parse_double(num, frame_time)) lx.fail("expected a frame time, found '" + printable(num) + "'");
    if (!(frame_time > 0) || !std::isfinite(frame_time))
      lx.fail("frame time must be a positive number of seconds, found '" + printable(num) + "'");
    frame_time_text = std::string(num);
  }
  lx.next_line();

  Skeleton skeleton;
  try {
    skeleton = Skeleton(std::move(h.joints), std::move(h.end_sites));
  } catch (const std::invalid_argument& e) {
    throw InputError(name, e.what());
  }
  const int C = skeleton.num_channels();
  const uint64_t want_values = static_cast<uint64_t>(declared) * static_cast<uint64_t>(C);
  if (want_values > limits.max_values)
    throw InputError(name, frames_line, "Frames: " + std::to_string(declared) + " x " + std::to_string(C) +
                                            " channels is over the limit of " + std::to_string(limits.max_values) + " values");
  const size_t data_start = lx.pos();
  const std::string_view data = text.substr(data_start);
  // Every value takes at least two characters (digit and separator): a declared count the rest of
  // the file cannot hold is refused before any memory is taken for it.
  if (C > 0 && want_values > data.size() / 2 + 1 && want_values > (1u << 20))
    throw InputError(name, frames_line,
                     "Frames: declares " + std::to_string(declared) + " frames but the file can hold at most " +
                         std::to_string((data.size() / 2 + 1) / C));

  auto source = std::make_shared<BvhSource>();
  source->format = "bvh";
  source->frame_time_text = frame_time_text;
  source->values.resize(declared, C);
  if (options.keep_text) {
    source->token_start.reserve(want_values);
    source->token_length.reserve(want_values);
  }
  size_t p = 0;
  long line = lx.line();
  int64_t frame = 0;
  while (frame < declared) {
    if (p >= data.size())
      throw InputError(name, line, "file ends after " + std::to_string(frame) + " of the " + std::to_string(declared) +
                                       " frames that 'Frames:' declares");
    size_t eol = data.find('\n', p);
    if (eol == std::string_view::npos) eol = data.size();
    const int count = parse_motion_line(data, p, eol, skeleton, options.allow_nonfinite, name, line, frame,
                                        source->values.data() + static_cast<size_t>(frame) * C, options.keep_text ? source.get() : nullptr, data_start);
    if (count == 0 && C > 0) {  // blank line
      p = eol + 1;
      ++line;
      continue;
    }
    if (count != C)
      throw InputError(name, line, "motion line has " + std::to_string(count) + " values, the CHANNELS declare " + std::to_string(C));
    ++frame;
    p = eol + 1;
    ++line;
    if (C == 0 && p > data.size()) break;
  }
  // Anything but whitespace after the declared frames: a warning, as real exporters write it.
  if (p < data.size()) {
    std::string_view rest = data.substr(p);
    long extra = 0;
    size_t q = 0;
    while (q < rest.size()) {
      size_t e = rest.find('\n', q);
      if (e == std::string_view::npos) e = rest.size();
      bool blank = std::all_of(rest.begin() + q, rest.begin() + e, is_space);
      if (!blank) ++extra;
      q = e + 1;
    }
    if (extra > 0 && warnings)
      warnings->push_back(name + ":" + std::to_string(line) + ": " + std::to_string(extra) +
                          " motion line(s) beyond the " + std::to_string(declared) + " that 'Frames:' declares; they were ignored");
  }
  if (options.keep_text) source->text = std::string(text);

  const double unit = options.unit_mm >= 0 ? options.unit_mm : guess_unit_mm(skeleton.rest_height());
  skeleton.set_unit_mm(unit);
  Motion m(skeleton, 1.0 / frame_time, static_cast<int>(declared));
  for (int f = 0; f < m.num_frames(); ++f) {
    const double* v = source->values.data() + static_cast<size_t>(f) * C;
    for (int j = 0; j < m.num_joints(); ++j) joint_pose_from_channels(m.skeleton(), j, v, m.rotation(f, j), m.translation(f, j));
  }
  std::vector<int> rows(m.num_frames());
  for (int f = 0; f < m.num_frames(); ++f) rows[f] = f;
  m.set_source(std::move(source), std::move(rows));
  return m;
}

Motion read_bvh(const std::string& path, const BvhReadOptions& options, std::vector<std::string>* warnings) {
  const std::string text = read_file(path, options.limits.max_file_bytes);
  return parse_bvh(text, path, options, warnings);
}

namespace {

// Channel values of joint j for a pose (degrees for rotations), nearest `reference` angles.
void channels_from_pose(const Skeleton& sk, int j, const Quat& q, const Vec3& t, const double* reference, double* out) {
  const Joint& jt = sk.joint(j);
  std::vector<int> rot_index;
  std::vector<Axis> axes;
  for (size_t i = 0; i < jt.channels.size(); ++i) {
    if (is_rotation(jt.channels[i])) {
      rot_index.push_back(static_cast<int>(i));
      axes.push_back(static_cast<Axis>(channel_axis(jt.channels[i])));
    } else {
      out[i] = t[channel_axis(jt.channels[i])];
    }
  }
  if (axes.empty()) return;
  // Complete a partial order with the missing axes; their angles are dropped.
  EulerOrder order{};
  bool used[3] = {};
  for (size_t i = 0; i < axes.size(); ++i) {
    order[i] = axes[i];
    used[static_cast<int>(axes[i])] = true;
  }
  for (size_t i = axes.size(), a = 0; i < 3; ++i) {
    while (used[a]) ++a;
    order[i] = static_cast<Axis>(a);
    used[a] = true;
  }
  Vec3 ref = Vec3::Zero();
  for (size_t i = 0; i < axes.size(); ++i) ref[i] = reference[rot_index[i]] * kDeg;
  const Vec3 e = quat_to_euler_near(order, q, ref);
  for (size_t i = 0; i < axes.size(); ++i) out[rot_index[i]] = e[i] / kDeg;
}

void write_joint(std::ostream& o, const Skeleton& sk, int j, const std::vector<std::vector<int>>& children,
                 const std::vector<std::vector<int>>& ends, int depth) {
  const std::string ind(depth, '\t');
  const Joint& jt = sk.joint(j);
  o << ind << (j == 0 ? "ROOT " : "JOINT ") << jt.name << "\n" << ind << "{\n";
  o << ind << "\tOFFSET " << format_number(jt.offset.x()) << " " << format_number(jt.offset.y()) << " "
    << format_number(jt.offset.z()) << "\n";
  o << ind << "\tCHANNELS " << jt.channels.size();
  for (Channel c : jt.channels) o << " " << channel_name(c);
  o << "\n";
  for (int e : ends[j]) {
    const Vec3& off = sk.end_sites()[e].offset;
    o << ind << "\tEnd Site\n" << ind << "\t{\n" << ind << "\t\tOFFSET " << format_number(off.x()) << " "
      << format_number(off.y()) << " " << format_number(off.z()) << "\n" << ind << "\t}\n";
  }
  for (int c : children[j]) write_joint(o, sk, c, children, ends, depth + 1);
  o << ind << "}\n";
}

}  // namespace

std::string format_bvh_header(const Motion& m, long frames) {
  const Skeleton& sk = m.skeleton();
  const int J = sk.num_joints();
  std::ostringstream o;
  std::vector<std::vector<int>> children(J), ends(J);
  for (int j = 1; j < J; ++j) children[sk.parent(j)].push_back(j);
  for (size_t e = 0; e < sk.end_sites().size(); ++e) ends[sk.end_sites()[e].parent].push_back(static_cast<int>(e));
  o << "HIERARCHY\n";
  write_joint(o, sk, 0, children, ends, 0);
  o << "MOTION\nFrames:\t" << frames << "\n";
  const auto* src = dynamic_cast<const BvhSource*>(m.source().get());
  if (src && src->values.cols() != sk.num_channels()) src = nullptr;
  if (src && !src->frame_time_text.empty() && std::abs(1.0 / m.fps() - std::strtod(src->frame_time_text.c_str(), nullptr)) < 1e-15)
    o << "Frame Time:\t" << src->frame_time_text << "\n";
  else
    o << "Frame Time:\t" << format_number(1.0 / m.fps()) << "\n";
  return o.str();
}

BvhLineWriter::BvhLineWriter(const Skeleton& sk) : prev_row_(sk.num_channels(), 0.0) {
  const int J = sk.num_joints();
  std::vector<std::vector<int>> children(J);
  for (int j = 1; j < J; ++j) children[sk.parent(j)].push_back(j);
  // The motion lines list channels in the order the hierarchy was written (depth-first), which
  // differs from the skeleton's order when that is not depth-first (SMPL's is not).
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    order_.push_back(j);
    for (auto it = children[j].rbegin(); it != children[j].rend(); ++it) stack.push_back(*it);
  }
}

std::string BvhLineWriter::line(const Motion& m, int f) {
  const Skeleton& sk = m.skeleton();
  const int C = sk.num_channels();
  const auto* src = dynamic_cast<const BvhSource*>(m.source().get());
  if (src && src->values.cols() != C) src = nullptr;
  std::vector<double> src_row(C), out_row(C);
  const int r = src ? m.source_row(f) : -1;
  if (r >= 0)
    for (int c = 0; c < C; ++c) src_row[c] = src->values(r, c);
  std::string line;
  for (int j : order_) {
    const int base = sk.channel_offset(j);
    const int n = static_cast<int>(sk.joint(j).channels.size());
    if (n == 0) continue;
    bool same = false;
    if (r >= 0) {
      Quat q;
      Vec3 t;
      joint_pose_from_channels(sk, j, src_row.data(), q, t);
      same = q.coeffs() == m.rotation(f, j).coeffs() && t == m.translation(f, j);
    }
    if (same) {
      for (int c = base; c < base + n; ++c) {
        out_row[c] = src_row[c];
        if (!line.empty()) line += ' ';
        if (src->has_text()) {
          const size_t k = static_cast<size_t>(r) * C + c;
          line.append(src->text, src->token_start[k], src->token_length[k]);
        } else {
          line += format_number(src_row[c]);
        }
      }
    } else {
      bool finite_source = r >= 0;
      for (int c = base; c < base + n && finite_source; ++c) finite_source = std::isfinite(src_row[c]);
      channels_from_pose(sk, j, m.rotation(f, j), m.translation(f, j), (finite_source ? src_row.data() : prev_row_.data()) + base,
                         out_row.data() + base);
      for (int c = base; c < base + n; ++c) {
        if (!line.empty()) line += ' ';
        line += format_number(out_row[c]);
      }
    }
  }
  prev_row_ = out_row;
  return line;
}

std::string format_bvh(const Motion& m) {
  std::string out = format_bvh_header(m, m.num_frames());
  BvhLineWriter lines(m.skeleton());
  for (int f = 0; f < m.num_frames(); ++f) {
    out += lines.line(m, f);
    out += '\n';
  }
  return out;
}

BvhStreamReader::BvhStreamReader(std::istream& in, std::string name, const BvhReadOptions& options, long lines_before)
    : in_(in), name_(std::move(name)), options_(options), line_(lines_before) {
  // The header's lines, up to "Frame Time:"; the frame count is read here and the header parsed
  // with a count of 0, so that parse_bvh checks everything else as it does for a file.
  std::string text, line;
  long frames_line = 0;
  bool frame_time = false;
  while (!frame_time && std::getline(in_, line)) {
    ++line_;
    if (text.size() + line.size() > options_.limits.max_file_bytes) throw InputError(name_, line_, "the header is over the size limit");
    std::string_view v = line;
    while (!v.empty() && is_space(v.front())) v.remove_prefix(1);
    const std::string head = lower(v.substr(0, 6));
    if (head.rfind("frames", 0) == 0) {
      frames_line = line_;
      std::string_view num = v.substr(6);
      while (!num.empty() && (is_space(num.front()) || num.front() == ':')) num.remove_prefix(1);
      while (!num.empty() && is_space(num.back())) num.remove_suffix(1);
      double d;
      if (!parse_double(num, d) || d != std::floor(d) || d < 0)
        throw InputError(name_, line_, "expected a frame count after 'Frames:', found '" + printable(num) + "'");
      if (d > static_cast<double>(options_.limits.max_frames))
        throw InputError(name_, line_, "Frames: " + std::string(num) + " is over the limit of " + std::to_string(options_.limits.max_frames) + " frames");
      declared_ = static_cast<long>(d);
      line = "Frames: 0";
    } else if (frames_line > 0 && head.rfind("frame", 0) == 0) {
      frame_time = true;
    }
    text += line;
    text += '\n';
  }
  if (!frame_time)
    throw InputError(name_, line_, frames_line > 0 ? "the input ends before the header's 'Frame Time:' line"
                                                   : "the input ends before the header's 'Frames:' line (a BVH starts with HIERARCHY, then MOTION, Frames:, Frame Time:)");
  BvhReadOptions header_options = options_;
  header_options.keep_text = false;
  header_ = parse_bvh(std::string(lines_before, '\n') + text, name_, header_options);
}

bool BvhStreamReader::next(Motion& frame) {
  const Skeleton& sk = header_.skeleton();
  const int C = sk.num_channels();
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    auto src = std::make_shared<BvhSource>();
    src->format = "bvh";
    src->frame_time_text = dynamic_cast<const BvhSource&>(*header_.source()).frame_time_text;
    src->values.resize(1, C);
    const int count = parse_motion_line(line, 0, line.size(), sk, options_.allow_nonfinite, name_, line_, frames_, src->values.data(),
                                        options_.keep_text ? src.get() : nullptr, 0);
    if (count == 0 && C > 0) continue;  // blank line
    if (count != C)
      throw InputError(name_, line_, "motion line has " + std::to_string(count) + " values, the CHANNELS declare " + std::to_string(C));
    if (options_.keep_text) src->text = std::move(line);
    Motion m(header_.shared_skeleton(), header_.fps(), 1);
    for (int j = 0; j < m.num_joints(); ++j) joint_pose_from_channels(sk, j, src->values.data(), m.rotation(0, j), m.translation(0, j));
    m.set_source(std::move(src), {0});
    frame = std::move(m);
    ++frames_;
    return true;
  }
  if (in_.bad()) throw InputError(name_, line_, "the input could not be read");
  return false;
}

void write_bvh(const Motion& motion, const std::string& path) { write_file_atomically(path, format_bvh(motion)); }

}  // namespace mdn
