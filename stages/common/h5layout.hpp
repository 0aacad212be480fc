#pragma once
// A stage group's HDF5 layout as one table of entries, each naming a dataset or attribute, its
// units and the field of the stage's Output it holds. write() and read() walk the same table,
// so what is written is what is read back (read(write(x)) == x for every stored field) and the
// layout can be listed (items()) for the docs. A third walk, expose(), hands the same fields,
// under the same names, to a FieldSink (field_sink.hpp: the Python module). Entries use the h5store
// helpers, so every numeric dataset has a `units` attribute and every scalar attribute carries its
// units in its name.

#include <Eigen/Core>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "stages/common/field_sink.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/stage.hpp"

namespace quadwalk::h5 {

template <class Out>
class Layout {
 public:
  // A column of a table: a std::vector<double> of the Output.
  struct TableColumn {
    std::string name, unit;
    std::function<std::vector<double>&(Out&)> at;
  };
  // One field of a record type R, stored as one list attribute <prefix><suffix>.
  template <class R>
  struct RecordField {
    std::string suffix, unit;
    std::function<double(const R&)> get;
    std::function<void(R&, double)> set;
  };

  // A double scalar (attribute named with its units).
  template <class At>
  Layout& scalar(std::string name, std::string unit, At at, std::string doc = {}) {
    add(
        {name, "attribute", unit, doc},
        [=](h5::Group& g, const Out& o) { write_scalar(g, name, get(at, o), unit); },
        [=](const h5::Group& g, Out& o) { std::invoke(at, o) = read_scalar(g, name); },
        [=](FieldSink& s, const Out& o) { s.number(name, unit, get(at, o)); });
    return *this;
  }
  // An integer (int, long or bool field) as a long attribute.
  template <class At>
  Layout& integer(std::string name, At at, std::string doc = {}) {
    add(
        {name, "attribute", "", doc},
        [=](h5::Group& g, const Out& o) { set_attr(g, name, static_cast<long>(get(at, o))); },
        [=](const h5::Group& g, Out& o) {
          auto& f = std::invoke(at, o);
          f = static_cast<std::remove_reference_t<decltype(f)>>(attr_long(g, name));
        },
        [=](FieldSink& s, const Out& o) { s.integer(name, static_cast<long>(get(at, o))); });
    return *this;
  }
  // A text field as a string attribute.
  template <class At>
  Layout& text(std::string name, At at, std::string doc = {}) {
    add(
        {name, "attribute", "", doc},
        [=](h5::Group& g, const Out& o) { set_attr(g, name, std::string(get(at, o))); },
        [=](const h5::Group& g, Out& o) { std::invoke(at, o) = attr_string(g, name); },
        [=](FieldSink& s, const Out& o) { s.text(name, std::string(get(at, o))); });
    return *this;
  }
  // Any field stored as text through a pair of conversions (enums).
  template <class At, class To, class From>
  Layout& text_as(std::string name, At at, To to, From from, std::string doc = {}) {
    add(
        {name, "attribute", "", doc},
        [=](h5::Group& g, const Out& o) { set_attr(g, name, std::string(to(get(at, o)))); },
        [=](const h5::Group& g, Out& o) { std::invoke(at, o) = from(attr_string(g, name)); },
        [=](FieldSink& s, const Out& o) { s.text(name, std::string(to(get(at, o)))); });
    return *this;
  }
  // A std::vector<double> as a list attribute.
  template <class At>
  Layout& list(std::string name, std::string unit, At at, std::string doc = {}) {
    add(
        {name, "list attribute", unit, doc},
        [=](h5::Group& g, const Out& o) { write_list(g, name, get(at, o), unit); },
        [=](const h5::Group& g, Out& o) { std::invoke(at, o) = read_list(g, name); },
        [=](FieldSink& s, const Out& o) { s.list(name, unit, get(at, o), true); });
    return *this;
  }
  // An Eigen matrix (rows = samples) as a dataset.
  template <class At>
  Layout& matrix(std::string name, std::string unit, At at, std::string doc = {}) {
    add(
        {name, "dataset", unit, doc},
        [=](h5::Group& g, const Out& o) { write_matrix(g, name, get(at, o), unit); },
        [=](const h5::Group& g, Out& o) { std::invoke(at, o) = read_matrix(g, name); },
        [=](FieldSink& s, const Out& o) { s.matrix(name, unit, get(at, o), true); });
    return *this;
  }
  // Any field stored as a matrix dataset through a pair of conversions.
  template <class At, class To, class From>
  Layout& matrix_as(std::string name, std::string unit, At at, To to, From from,
                    std::string doc = {}) {
    add(
        {name, "dataset", unit, doc},
        [=](h5::Group& g, const Out& o) { write_matrix(g, name, to(get(at, o)), unit); },
        [=](const h5::Group& g, Out& o) { std::invoke(at, o) = from(read_matrix(g, name)); },
        [=](FieldSink& s, const Out& o) { s.matrix(name, unit, to(get(at, o)), false); });
    return *this;
  }
  // One samples x 3 matrix per item, as a samples x items x 3 dataset.
  template <class At>
  Layout& array3(std::string name, std::string unit, At at, std::string doc = {}) {
    add(
        {name, "dataset", unit, doc},
        [=](h5::Group& g, const Out& o) { write_array3(g, name, get(at, o), unit); },
        [=](const h5::Group& g, Out& o) { std::invoke(at, o) = read_array3(g, name); },
        [=](FieldSink& s, const Out& o) { s.array3(name, unit, get(at, o)); });
    return *this;
  }
  // Equal-length series as one compound dataset (h5::write_table).
  Layout& table(std::string name, std::vector<TableColumn> columns, std::string doc = {}) {
    items_.push_back({name, "table", "", doc});
    for (const auto& c : columns)
      items_.push_back({name + "." + c.name, "table column", c.unit, ""});
    entries_.push_back({[=](h5::Group& g, const Out& o) {
                          std::vector<Column> cols;
                          for (const auto& c : columns) {
                            cols.push_back({c.name, &c.at(const_cast<Out&>(o)), c.unit});
                          }
                          write_table(g, name, cols);
                        },
                        [=](const h5::Group& g, Out& o) {
                          const Table t = read_table(g, name);
                          for (const auto& c : columns) c.at(o) = t.column(c.name);
                        },
                        [=](FieldSink& s, const Out& o) {
                          std::vector<FieldSink::TableColumn> cols;
                          for (const auto& c : columns) {
                            cols.push_back({c.name, c.unit, &c.at(const_cast<Out&>(o))});
                          }
                          s.table(name, cols);
                        }});
    return *this;
  }
  // A list of records (contacts, events), one list attribute per field.
  template <class R, class At>
  Layout& records(std::string prefix, At at, std::vector<RecordField<R>> fields,
                  std::string doc = {}) {
    for (const auto& f : fields)
      items_.push_back({prefix + f.suffix, "list attribute", f.unit, doc});
    entries_.push_back({[=](h5::Group& g, const Out& o) {
                          const std::vector<R>& rs = get(at, o);
                          for (const auto& f : fields) {
                            std::vector<double> v;
                            v.reserve(rs.size());
                            for (const R& r : rs) v.push_back(f.get(r));
                            write_list(g, prefix + f.suffix, v, f.unit);
                          }
                        },
                        [=](const h5::Group& g, Out& o) {
                          std::vector<R>& rs = std::invoke(at, o);
                          rs.clear();
                          for (std::size_t k = 0; k < fields.size(); ++k) {
                            const std::vector<double> v = read_list(g, prefix + fields[k].suffix);
                            if (k == 0) rs.resize(v.size());
                            if (v.size() != rs.size()) {
                              throw Error("read " + prefix + fields[k].suffix +
                                          ": list lengths of one record type differ in " +
                                          g.where());
                            }
                            for (std::size_t i = 0; i < v.size(); ++i) fields[k].set(rs[i], v[i]);
                          }
                        },
                        [=](FieldSink& s, const Out& o) {
                          const std::vector<R>& rs = get(at, o);
                          for (const auto& f : fields) {
                            std::vector<double> v;
                            v.reserve(rs.size());
                            for (const R& r : rs) v.push_back(f.get(r));
                            s.list(prefix + f.suffix, f.unit, v, false);
                          }
                        }});
    return *this;
  }
  // A value derived from stored fields, written for readers of the file (theta_hind_deg beside
  // theta_hind_rad) and not read back.
  Layout& derived_scalar(std::string name, std::string unit, std::function<double(const Out&)> fn,
                         std::string doc = {}) {
    add(
        {name, "attribute", unit, doc + (doc.empty() ? "" : "; ") + "derived, not read back"},
        [=](h5::Group& g, const Out& o) { write_scalar(g, name, fn(o), unit); },
        [](const h5::Group&, Out&) {},
        [=](FieldSink& s, const Out& o) { s.number(name, unit, fn(o)); });
    return *this;
  }
  // A fixed text attribute for readers (axes conventions).
  Layout& note(std::string name, std::string value) {
    add(
        {name, "attribute", "", value}, [=](h5::Group& g, const Out&) { set_attr(g, name, value); },
        [](const h5::Group&, Out&) {}, [=](FieldSink& s, const Out&) { s.text(name, value); });
    return *this;
  }
  // A whole adapter written by hand (the load stage's /raw group), with its own round-trip test;
  // `e` hands the group's fields to a FieldSink under the names `w` writes.
  Layout& adapter(std::function<void(h5::Group&, const Out&)> w,
                  std::function<Out(const h5::Group&)> r,
                  std::function<void(FieldSink&, const Out&)> e, std::string doc) {
    items_.push_back({"(group)", "adapter", "", doc});
    entries_.push_back({std::move(w), [r](const h5::Group& g, Out& o) { o = r(g); }, std::move(e)});
    return *this;
  }

  void write(h5::Group& g, const Out& o) const {
    for (const auto& e : entries_) e.write(g, o);
  }
  Out read(const h5::Group& g) const {
    Out o{};
    for (const auto& e : entries_) e.read(g, o);
    return o;
  }
  void expose(FieldSink& s, const Out& o) const {
    for (const auto& e : entries_) e.expose(s, o);
  }
  const std::vector<LayoutItem>& items() const { return items_; }

 private:
  struct Entry {
    std::function<void(h5::Group&, const Out&)> write;
    std::function<void(const h5::Group&, Out&)> read;
    std::function<void(FieldSink&, const Out&)> expose;
  };
  // The accessor used for writing: the same one as for reading, on the (unmodified) output.
  template <class At>
  static decltype(auto) get(const At& at, const Out& o) {
    return std::invoke(at, const_cast<Out&>(o));
  }
  void add(LayoutItem item, std::function<void(h5::Group&, const Out&)> w,
           std::function<void(const h5::Group&, Out&)> r,
           std::function<void(FieldSink&, const Out&)> e) {
    items_.push_back(std::move(item));
    entries_.push_back({std::move(w), std::move(r), std::move(e)});
  }
  std::vector<Entry> entries_;
  std::vector<LayoutItem> items_;
};

}  // namespace quadwalk::h5
