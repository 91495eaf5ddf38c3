// #fopen / #fclose / #read / #write and #debug, as POV-Ray 3.7 runs them (measured):
// * a handle is a global identifier; #fclose and reading past the end delete it, so
//   defined(F) and #ifdef (F) tell whether the file is still open;
// * #read takes comma-separated float, vector and string literals (a sign and exponents
//   allowed, nothing else); after a value a comma is taken, and a value followed by the end of
//   the file closes it at once ("1,2,3" gives three reads, "1,2,3,\n" four: the fourth finds
//   the end, closes the file and leaves its variable as it was);
// * #write prints floats as %g, vectors as <a,b,c> followed by a space, strings as they are;
//   it refuses colours. Files are read where the scene may read (parser/file_access.h) and
//   written only under an --allow-write folder.
#include <fstream>
#include <iostream>

#include "parser/evaluator.h"
#include "parser/language/scene_files.h"

namespace pss {

namespace {

// The data file's text. A binary file is refused whole, so no message quotes its bytes.
std::string read_whole(const std::string& path, const FileLoc& loc, const std::string& name) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw_error(loc, "cannot read #fopen file \"" + name + "\"");
  const auto size = static_cast<size_t>(in.tellg());
  if (size > SceneFiles::kMaxReadBytes)
    throw_error(loc, "#fopen file \"" + name + "\" is larger than " + std::to_string(SceneFiles::kMaxReadBytes) +
                         " bytes");
  std::string text(size, '\0');
  in.seekg(0);
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (!in) throw_error(loc, "cannot read #fopen file \"" + name + "\"");
  if (text.find('\0') != std::string::npos)
    throw_error(loc, "#fopen file \"" + name + "\" is not a text file (it contains NUL bytes)");
  return text;
}

// A float literal of a data file: [sign] number.
double signed_number(const std::vector<Token>& toks, size_t& i) {
  double sign = 1;
  if (toks[i].is_punct("-") || toks[i].is_punct("+")) sign = toks[i++].is_punct("-") ? -1 : 1;
  if (toks[i].kind != TokenKind::Number)
    throw_error(toks[i].loc, "expected a float literal in the data file, found " + toks[i].describe());
  return sign * toks[i++].number;
}

}  // namespace

void Evaluator::debug_message(const std::string& text) {
  if (options_.debug_output) options_.debug_output(text);
  else std::cerr << text << std::flush;
}

void Evaluator::file_io(const Item& it) {
  if (it.word == "fopen") return file_open(it);
  Slot* slot = find_slot(it.file_handle);
  const bool open = slot && *slot && (*slot)->kind == ValueKind::File;
  // POV-Ray ignores #fclose of a name that holds no open file: fileio.pov closes a file its
  // #read already closed at the end of the data.
  if (!open && it.word == "fclose") return;
  if (!open)
    throw_error(it.loc, "'" + it.file_handle + "' is not an open file (#fopen it first)");
  const int handle = static_cast<int>((*slot)->v[0]);
  SceneFile& f = files_.open.at(handle);
  if (it.word == "fclose") return file_close(it.file_handle, handle, it.loc);
  if (it.word == "read") {
    if (!f.reading) throw_error(it.loc, "file '" + it.file_handle + "' was opened for writing, not reading");
    return file_read(it, handle);
  }
  if (f.reading) throw_error(it.loc, "file '" + it.file_handle + "' was opened for reading, not writing");
  file_write(it, handle);
}

void Evaluator::file_open(const Item& it) {
  if (const Value* v = lookup(it.file_handle); v && v->kind == ValueKind::File)
    throw_error(it.loc, "file handle '" + it.file_handle + "' is already open (#fclose it first)");
  const std::string name = eval_string(*it.args[0]);
  SceneFile f;
  f.name = name;
  f.reading = it.file_mode == "read";
  f.append = it.file_mode == "append";
  const FileLookup found = f.reading ? find_file(name, dirs_.back(), "#fopen file")
                                     : access_.writable(name, "#fopen file");
  if (found.path.empty()) throw_error(it.args[0]->loc, found.error);
  f.path = found.path;
  if (f.reading) {
    f.source = std::make_unique<SourceFile>(SourceFile{f.path, read_whole(f.path, it.args[0]->loc, name)});
    f.tokens = tokenize(*f.source);
  }
  const int handle = files_.next_handle++;
  files_.open.emplace(handle, std::move(f));
  Value v = Value::of(ValueKind::File);
  v.v = {static_cast<double>(handle)};
  Slot& slot = scopes_.front()[it.file_handle];  // handles are global, as in POV-Ray
  store(slot, std::move(v), it.loc);
}

void Evaluator::file_close(const std::string& handle_name, int handle, const FileLoc& loc) {
  auto node = files_.open.extract(handle);
  for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
    if (auto v = s->find(handle_name); v != s->end()) {
      s->erase(v);
      break;
    }
  if (!node.mapped().reading) flush_scene_file(node.mapped(), loc);
}

void Evaluator::file_read(const Item& it, int handle) {
  for (const ExprPtr& target : it.args) {
    SceneFile& f = files_.open.at(handle);
    if (f.tokens[f.next].kind == TokenKind::End) return file_close(it.file_handle, handle, it.loc);
    Value v = read_literal(f);
    store_read_value(*target, std::move(v));
    if (f.tokens[f.next].is_punct(",")) ++f.next;
    else if (f.tokens[f.next].kind == TokenKind::End) return file_close(it.file_handle, handle, it.loc);
  }
}

// A float, vector or string literal of a data file.
Value Evaluator::read_literal(SceneFile& f) {
  const std::vector<Token>& toks = f.tokens;
  size_t& i = f.next;
  if (toks[i].kind == TokenKind::String) return Value::string(toks[i++].text);
  if (!toks[i].is_punct("<")) return Value::number(signed_number(toks, i));
  const FileLoc open = toks[i++].loc;
  std::vector<double> c;
  while (!toks[i].is_punct(">")) {
    if (toks[i].kind == TokenKind::End)
      throw_error(open, "this '<' in the data file has no closing '>'");
    if (c.size() == 5) throw_error(toks[i].loc, "a vector in the data file has more than 5 components");
    c.push_back(signed_number(toks, i));
    if (toks[i].is_punct(",")) ++i;
  }
  ++i;
  if (c.size() < 2) throw_error(open, "a vector in the data file needs 2 to 5 components");
  return Value::vec(std::move(c));
}

// #read's target: an undeclared identifier becomes a global; a declared float, vector or
// string keeps its scope and must get a value of its kind; an array element is set in place.
void Evaluator::store_read_value(const Expr& target, Value v) {
  if (target.kind == ExprKind::Index) {
    Value holder;
    Slot& s = indexed_slot(target, holder);
    if (s && s->kind != v.kind)
      throw_error(target.loc, "#read gives " + std::string(kind_name(v.kind)) + " where the element holds " +
                                  kind_name(s->kind));
    store(s, std::move(v), target.loc);
    return;
  }
  if (target.kind != ExprKind::Ident || is_reserved(target.text))
    throw_error(target.loc, "#read needs identifiers to read into");
  Slot* slot = find_slot(target.text);
  if (!slot) slot = &scopes_.front()[target.text];
  if (*slot && (*slot)->kind != v.kind)
    throw_error(target.loc, "#read gives " + std::string(kind_name(v.kind)) + " for '" + target.text + "', which holds " +
                                kind_name((*slot)->kind));
  store(*slot, std::move(v), target.loc);
}

// The values are items: a directive among them runs as it comes (a loop may give many values,
// or close the file, which is checked after).
void Evaluator::file_write(const Item& it, int handle) {
  std::string out;
  walk(it.body, [&](const Item& value) {
    const Expr& e = *value.args[0];
    const Value v = eval(e);
    if (value.kind == ItemKind::Keyword) {  // a binary type and its value
      if (v.kind != ValueKind::Float && v.kind != ValueKind::Vector)
        throw_error(e.loc, "#write " + value.word + " needs a float or vector, found " + kind_name(v.kind));
      for (double c : v.v) out += binary_word(value.word, c);
    } else if (v.kind == ValueKind::String) {
      out += v.s;
    } else if (v.kind == ValueKind::Float) {
      out += written_float(v.v[0]);
    } else if (v.kind == ValueKind::Vector) {
      out += "<";
      for (size_t c = 0; c < v.v.size(); ++c) {
        if (c) out += ',';
        out += written_float(v.v[c]);
      }
      out += "> ";
    } else {
      throw_error(e.loc, "#write writes floats, vectors and strings, not " + std::string(kind_name(v.kind)));
    }
    if (files_.written + out.size() > SceneFiles::kMaxWrittenBytes)
      throw_error(it.loc, "the scene wrote more than " + std::to_string(SceneFiles::kMaxWrittenBytes) +
                              " bytes with #write");
  });
  const auto f = files_.open.find(handle);
  if (f == files_.open.end())
    throw_error(it.loc, "'" + it.file_handle + "' was closed while its #write ran");
  files_.written += out.size();
  f->second.text += out;
}

// At the end of a parse that succeeded: files still open for writing are written, as
// POV-Ray closes them then.
void Evaluator::close_files_at_end(const FileLoc& loc) {
  for (auto& [handle, f] : files_.open)
    if (!f.reading) flush_scene_file(f, loc);
  files_.open.clear();
}

}  // namespace pss
