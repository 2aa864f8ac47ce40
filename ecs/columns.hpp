// columns.hpp: row operations on a structure-of-arrays table, derived from its one column list.
// A table (ParticleTable, ContactTable, BondTable, ...) keeps one std::vector per attribute and
// names them once, in a static member
//     static auto columns(auto& t) { return std::tie(t.a, t.b, ...); }
// Every operation here walks that list, so a new column is declared in its table and nowhere
// else; append_row() and set_row() take one value per column, in list order, of exactly the
// column's type (a missed or misplaced value does not compile instead of converting silently).
// A table whose members are all columns asserts only_columns after its definition, so a column
// missing from the list does not compile either. All columns of a table hold one value per row:
// lengths_agree() tests it, and every operation that changes the row count asserts it
// afterwards (debug builds; NDEBUG removes the check). The one exception is an OptionalColumn:
// it is either empty (absent: every row takes one value that its readers know, a material's, say)
// or holds one value per row; the row operations leave an absent one alone, and append_row()
// and set_row() take a std::optional for it (a value exactly where the column is present).
// A SparseColumn holds values for some rows only (data that few rows have): the rows that have
// one, ascending, and their values; the row operations move a row's value with its row, and
// append_row() and set_row() take a std::optional for it (a value: the row has one), and
// copy_row() leaves it alone (so that tasks may copy rows at once; its few entries are carried
// by the caller). Its writers that add or drop a row's value run one at a time; values in place
// may be written by several tasks at once (distinct rows).
// The tables stay plain structs with named members, so kernels keep reading B.kn[b].
#pragma once
#include <algorithm>
#include <cassert>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace gf {

// A column a table may leave empty (see above): a std::vector with a name that says so.
template <class T>
struct OptionalColumn : std::vector<T> {
  using std::vector<T>::vector;
};

template <class Column>
inline constexpr bool is_optional_column = false;
template <class T>
inline constexpr bool is_optional_column<OptionalColumn<T>> = true;

// A column with values for some rows only (see above).
template <class T>
struct SparseColumn {
  using value_type = T;
  std::vector<uint32_t> rows;  // the rows that have a value, ascending
  std::vector<T> values;       // values[k] is row rows[k]'s

  size_t entries() const { return rows.size(); }
  // Row r's value, or nullptr if it has none (binary search).
  const T* find(size_t r) const {
    const auto at = std::lower_bound(rows.begin(), rows.end(), r);
    return at != rows.end() && *at == r ? &values[static_cast<size_t>(at - rows.begin())] : nullptr;
  }
  T* find(size_t r) { return const_cast<T*>(std::as_const(*this).find(r)); }
  // Gives row r the value v (a new entry or over the old one).
  void set(size_t r, const T& v) {
    const auto at = std::lower_bound(rows.begin(), rows.end(), r);
    const auto k = at - rows.begin();
    if (at != rows.end() && *at == r) {
      values[static_cast<size_t>(k)] = v;
      return;
    }
    rows.insert(at, static_cast<uint32_t>(r));
    values.insert(values.begin() + k, v);
  }
  // Row r has no value from here on.
  void erase(size_t r) {
    const auto at = std::lower_bound(rows.begin(), rows.end(), r);
    if (at == rows.end() || *at != r) return;
    values.erase(values.begin() + (at - rows.begin()));
    rows.erase(at);
  }
  // Appends an entry for row r, above every row held.
  void append(size_t r, const T& v) {
    assert((rows.empty() || rows.back() < r) && "sparse column: rows ascending");
    rows.push_back(static_cast<uint32_t>(r));
    values.push_back(v);
  }
  void clear() {
    rows.clear();
    values.clear();
  }
};

template <class Column>
inline constexpr bool is_sparse_column = false;
template <class T>
inline constexpr bool is_sparse_column<SparseColumn<T>> = true;

// Whether an optional column holds values (a plain column always does; a sparse one has no
// values per row to speak of and is never "present" to the per-row operations).
template <class Column>
bool present(const Column& column) {
  if constexpr (is_sparse_column<Column>)
    return false;
  else
    return !is_optional_column<Column> || !column.empty();
}

// Whether a sparse column fits a table of n rows: one value per entry, rows ascending, below n.
template <class T>
bool fits_rows(const SparseColumn<T>& column, size_t n) {
  return column.rows.size() == column.values.size() &&
         std::is_sorted(column.rows.begin(), column.rows.end()) &&
         std::adjacent_find(column.rows.begin(), column.rows.end()) == column.rows.end() &&
         (column.rows.empty() || column.rows.back() < n);
}

// The columns of a table (mutable or const), as a tuple of references to its vectors.
template <class Table>
auto columns_of(Table& t) {
  return std::remove_const_t<Table>::columns(t);
}

template <class Table>
inline constexpr size_t column_count =
    std::tuple_size_v<decltype(std::remove_const_t<Table>::columns(std::declval<Table&>()))>;

namespace detail {
template <class Tuple>
struct columns_size;
template <class... C>
struct columns_size<std::tuple<C&...>> {
  static constexpr size_t value = (sizeof(C) + ... + 0);
};
}  // namespace detail

// True if the table holds nothing but its listed columns (its size is the sum of theirs), so a
// member declared and left out of columns() fails the table's static_assert.
template <class Table>
inline constexpr bool only_columns =
    sizeof(Table) ==
    detail::columns_size<decltype(std::remove_const_t<Table>::columns(std::declval<Table&>()))>::value;

// Calls f(column) on every column of the table, in list order.
template <class Table, class F>
void for_each_column(Table& t, F&& f) {
  std::apply([&](auto&... column) { (f(column), ...); }, columns_of(t));
}

// True if every column (every present optional one) has as many values as the first one, and
// every sparse column fits its rows.
template <class Table>
bool lengths_agree(const Table& t) {
  const size_t n = std::get<0>(columns_of(t)).size();
  bool agree = true;
  for_each_column(t, [&]<class C>(const C& column) {
    if constexpr (is_sparse_column<C>)
      agree = agree && fits_rows(column, n);
    else
      agree = agree && (!present(column) || column.size() == n);
  });
  return agree;
}

// Debug builds: aborts if a row operation left columns of different lengths.
template <class Table>
void check_lengths([[maybe_unused]] const Table& t) {
  assert(lengths_agree(t) && "table columns of different lengths");
}

namespace detail {

// Calls f(column, value) for the k-th column and the k-th value, for every k.
template <class Table, class F, class... V>
void zip_values(Table& t, F&& f, V&&... values) {
  static_assert(sizeof...(V) == column_count<Table>, "one value per column, in list order");
  auto cols = columns_of(t);
  [&]<size_t... k>(std::index_sequence<k...>) { (f(std::get<k>(cols), std::forward<V>(values)), ...); }
  (std::index_sequence_for<V...>{});
}

// The value a row operation takes for a column: the column's type, or a std::optional of it
// for an optional column (a value exactly where the column is present) and a sparse one (a
// value where the row has one).
template <class Column>
using row_value_t =
    std::conditional_t<is_optional_column<Column> || is_sparse_column<Column>,
                       std::optional<typename Column::value_type>, typename Column::value_type>;

template <class Column, class V>
inline constexpr bool exact_value = std::same_as<std::remove_cvref_t<V>, row_value_t<Column>>;

// Calls f(plain value) for a plain column's value or a given optional one.
template <class Column, class V, class F>
void with_value(Column&, V&& v, F&& f) {
  if constexpr (is_optional_column<Column>) {
    if (v) f(*std::forward<V>(v));
  } else {
    f(std::forward<V>(v));
  }
}

}  // namespace detail

// Appends one row: one value per column, in list order, each of exactly the column's type
// (std::optional for an optional column: a value if and only if it is present).
template <class Table, class... V>
void append_row(Table& t, V&&... values) {
  const size_t r = std::get<0>(columns_of(t)).size();
  detail::zip_values(
      t,
      [r]<class C, class X>(C& column, X&& v) {
        static_assert(detail::exact_value<C, X>, "append_row: value type differs from the column's");
        if constexpr (is_sparse_column<C>) {
          if (v) column.append(r, *v);
        } else {
          detail::with_value(column, std::forward<X>(v),
                             [&](auto&& x) { column.push_back(std::forward<decltype(x)>(x)); });
        }
      },
      std::forward<V>(values)...);
  check_lengths(t);
}

// Overwrites row r: one value per column, in list order, each of exactly the column's type
// (std::optional for an optional column, as in append_row).
template <class Table, class... V>
void set_row(Table& t, size_t r, V&&... values) {
  detail::zip_values(
      t,
      [r]<class C, class X>(C& column, X&& v) {
        static_assert(detail::exact_value<C, X>, "set_row: value type differs from the column's");
        if constexpr (is_sparse_column<C>) {
          if (v)
            column.set(r, *v);
          else
            column.erase(r);
        } else {
          detail::with_value(column, std::forward<X>(v),
                             [&](auto&& x) { column[r] = std::forward<decltype(x)>(x); });
        }
      },
      std::forward<V>(values)...);
}

namespace detail {
template <class C>
void copy_value(C& to, size_t r, const C& from, size_t o) {
  if constexpr (!is_sparse_column<C>)
    if (present(to)) to[r] = from[o];
}
}  // namespace detail

// Row r of `to` becomes a copy of row o of `from` (every column; an optional column where `to`
// has it; not a sparse column, see above). Tasks may copy distinct rows at once.
template <class Table>
void copy_row(Table& to, size_t r, const Table& from, size_t o) {
  auto dst = columns_of(to);
  const auto src = columns_of(from);
  [&]<size_t... k>(std::index_sequence<k...>) {
    (detail::copy_value(std::get<k>(dst), r, std::get<k>(src), o), ...);
  }
  (std::make_index_sequence<column_count<Table>>{});
}

// New value r of one column is old value rows[r].
template <class T>
void gather_column(std::vector<T>& column, std::span<const uint32_t> rows) {
  std::vector<T> out(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) out[r] = column[rows[r]];
  column.swap(out);
}

// The same for a sparse column of a table of old_rows rows: each value goes with its row, the
// values of rows not kept are dropped.
template <class T>
void gather_column(SparseColumn<T>& column, std::span<const uint32_t> rows, size_t old_rows) {
  constexpr uint32_t kGone = 0xffffffffu;
  std::vector<uint32_t> new_row(old_rows, kGone);
  for (size_t r = 0; r < rows.size(); ++r) new_row[rows[r]] = static_cast<uint32_t>(r);
  std::vector<std::pair<uint32_t, T>> kept;
  for (size_t k = 0; k < column.entries(); ++k)
    if (new_row[column.rows[k]] != kGone) kept.emplace_back(new_row[column.rows[k]], column.values[k]);
  std::sort(kept.begin(), kept.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
  SparseColumn<T> out;
  out.rows.reserve(kept.size());
  out.values.reserve(kept.size());
  for (const auto& [r, v] : kept) out.append(r, v);
  column = std::move(out);
}

// New row r holds old row rows[r]: permutes (rows a permutation) or keeps a subset in the given
// order (rows strictly increasing drops the others: removal).
template <class Table>
void gather_rows(Table& t, std::span<const uint32_t> rows) {
  const size_t old_rows = std::get<0>(columns_of(t)).size();
  for_each_column(t, [&]<class C>(C& column) {
    if constexpr (is_sparse_column<C>)
      gather_column(column, rows, old_rows);
    else if (present(column))
      gather_column(column, rows);
  });
  check_lengths(t);
}

// Every column to n rows; new rows value-initialised (a sparse column's without a value), kept
// rows unchanged.
template <class Table>
void resize_rows(Table& t, size_t n) {
  for_each_column(t, [n]<class C>(C& column) {
    if constexpr (is_sparse_column<C>) {
      const size_t kept = static_cast<size_t>(std::lower_bound(column.rows.begin(), column.rows.end(), n) -
                                              column.rows.begin());
      column.rows.resize(kept);
      column.values.resize(kept);
    } else if (present(column)) {
      column.resize(n);
    }
  });
  check_lengths(t);
}

// Every column to n value-initialised rows (zeros; a sparse column's without a value), old
// contents dropped.
template <class Table>
void assign_rows(Table& t, size_t n) {
  for_each_column(t, [n]<class C>(C& column) {
    if constexpr (is_sparse_column<C>)
      column.clear();
    else if (present(column))
      column.assign(n, {});
  });
  check_lengths(t);
}

// Capacity for n rows in every column (a sparse column's entries are not per row).
template <class Table>
void reserve_rows(Table& t, size_t n) {
  for_each_column(t, [n]<class C>(C& column) {
    if constexpr (!is_sparse_column<C>)
      if (present(column)) column.reserve(n);
  });
}

// Gives back the capacity beyond the rows held (columns that grew by doubling).
template <class Table>
void shrink_rows_to_fit(Table& t) {
  for_each_column(t, []<class C>(C& column) {
    if constexpr (is_sparse_column<C>) {
      column.rows.shrink_to_fit();
      column.values.shrink_to_fit();
    } else {
      column.shrink_to_fit();
    }
  });
}

// Bytes the columns' buffers hold (capacity, not only the rows in use; a sparse column's rows
// and values). A column of vectors or strings counts their headers, not what they point to.
template <class Table>
size_t column_bytes(const Table& t) {
  size_t total = 0;
  for_each_column(t, [&]<class C>(const C& column) {
    if constexpr (is_sparse_column<C>)
      total += column.rows.capacity() * sizeof(uint32_t) +
               column.values.capacity() * sizeof(typename C::value_type);
    else
      total += column.capacity() * sizeof(typename C::value_type);
  });
  return total;
}

// Which columns row_bytes() counts: those every row has (Plain: optional columns absent, no
// sparse entry for the row), or every column a row may hold a value in (Largest: optional
// columns present, a sparse column's entry for the row, its row index and value).
enum class RowColumns { Plain, Largest };

// Bytes one row takes in the columns (the sum of the column value sizes; no capacity slack).
template <class Table>
size_t row_bytes(RowColumns which = RowColumns::Plain) {
  const bool largest = which == RowColumns::Largest;
  size_t total = 0;
  Table t;
  for_each_column(t, [&]<class C>(const C&) {
    const size_t value = sizeof(typename C::value_type);
    if constexpr (is_sparse_column<C>)
      total += largest ? sizeof(uint32_t) + value : 0;
    else if constexpr (is_optional_column<C>)
      total += largest ? value : 0;
    else
      total += value;
  });
  return total;
}

}  // namespace gf
