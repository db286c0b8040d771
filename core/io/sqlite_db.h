#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <sqlite3.h>

#include "estimation/error.h"

namespace passo {

// A thin RAII layer over SQLite's C API: one connection, prepared statements with bound parameters, and
// errors as Result naming the database file and SQLite's message.
class SqliteDb {
 public:
  SqliteDb() = default;
  SqliteDb(SqliteDb&& other) noexcept;
  SqliteDb& operator=(SqliteDb&& other) noexcept;
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;
  ~SqliteDb();

  static Result<SqliteDb> open(const std::string& path);
  Result<void> exec(const std::string& sql);

  class Statement {
   public:
    Statement(sqlite3* db, sqlite3_stmt* stmt, std::string file) : m_db(db), m_stmt(stmt), m_file(std::move(file)) {}
    Statement(Statement&& other) noexcept;
    Statement(const Statement&) = delete;
    ~Statement();
    Statement& bind(int index, std::int64_t v);
    Statement& bind(int index, double v);
    Statement& bind(int index, const std::string& v);
    Statement& bind(int index, const std::vector<std::uint8_t>& blob);
    Statement& bindNull(int index);
    // Steps once: true while there is a row.
    Result<bool> step();
    Result<void> run();  // steps to the end
    [[nodiscard]] std::int64_t integer(int column) const;
    [[nodiscard]] double real(int column) const;
    [[nodiscard]] std::string text(int column) const;
    [[nodiscard]] std::vector<std::uint8_t> blob(int column) const;
    [[nodiscard]] bool isNull(int column) const;

   private:
    sqlite3* m_db;
    sqlite3_stmt* m_stmt;
    std::string m_file;
  };

  Result<Statement> prepare(const std::string& sql);
  [[nodiscard]] std::int64_t lastInsertId() const;
  [[nodiscard]] const std::string& file() const { return m_file; }

 private:
  sqlite3* m_db = nullptr;
  std::string m_file;
};

}  // namespace passo
