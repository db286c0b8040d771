#include "io/sqlite_db.h"

#include <utility>

namespace passo {

SqliteDb::SqliteDb(SqliteDb&& other) noexcept
    : m_db(std::exchange(other.m_db, nullptr)), m_file(std::move(other.m_file)) {}

SqliteDb& SqliteDb::operator=(SqliteDb&& other) noexcept {
  if (this != &other) {
    if (m_db) sqlite3_close(m_db);
    m_db = std::exchange(other.m_db, nullptr);
    m_file = std::move(other.m_file);
  }
  return *this;
}

SqliteDb::~SqliteDb() {
  if (m_db) sqlite3_close(m_db);
}

Result<SqliteDb> SqliteDb::open(const std::string& path) {
  SqliteDb db;
  db.m_file = path;
  if (sqlite3_open_v2(path.c_str(), &db.m_db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string why = db.m_db ? sqlite3_errmsg(db.m_db) : "out of memory";
    return fail("cannot open the workspace: " + why, path);
  }
  sqlite3_busy_timeout(db.m_db, 5000);
  return db;
}

Result<void> SqliteDb::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(m_db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message ? message : "unknown error";
    sqlite3_free(message);
    return fail(why, m_file);
  }
  return {};
}

Result<SqliteDb::Statement> SqliteDb::prepare(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(m_db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    return fail(std::string(sqlite3_errmsg(m_db)), m_file);
  }
  return Statement(m_db, stmt, m_file);
}

std::int64_t SqliteDb::lastInsertId() const {
  return sqlite3_last_insert_rowid(m_db);
}

SqliteDb::Statement::Statement(Statement&& other) noexcept
    : m_db(other.m_db), m_stmt(std::exchange(other.m_stmt, nullptr)), m_file(std::move(other.m_file)) {}

SqliteDb::Statement::~Statement() {
  if (m_stmt) sqlite3_finalize(m_stmt);
}

SqliteDb::Statement& SqliteDb::Statement::bind(int i, std::int64_t v) {
  sqlite3_bind_int64(m_stmt, i, v);
  return *this;
}
SqliteDb::Statement& SqliteDb::Statement::bind(int i, double v) {
  sqlite3_bind_double(m_stmt, i, v);
  return *this;
}
SqliteDb::Statement& SqliteDb::Statement::bind(int i, const std::string& v) {
  sqlite3_bind_text(m_stmt, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  return *this;
}
SqliteDb::Statement& SqliteDb::Statement::bind(int i, const std::vector<std::uint8_t>& blob) {
  sqlite3_bind_blob(m_stmt, i, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
  return *this;
}
SqliteDb::Statement& SqliteDb::Statement::bindNull(int i) {
  sqlite3_bind_null(m_stmt, i);
  return *this;
}

Result<bool> SqliteDb::Statement::step() {
  const int rc = sqlite3_step(m_stmt);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return fail(std::string(sqlite3_errmsg(m_db)), m_file);
}

Result<void> SqliteDb::Statement::run() {
  while (true) {
    auto row = step();
    if (!row) return tl::unexpected(row.error());
    if (!*row) return {};
  }
}

std::int64_t SqliteDb::Statement::integer(int c) const {
  return sqlite3_column_int64(m_stmt, c);
}
double SqliteDb::Statement::real(int c) const {
  return sqlite3_column_double(m_stmt, c);
}
std::string SqliteDb::Statement::text(int c) const {
  const auto* p = sqlite3_column_text(m_stmt, c);
  return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
}
std::vector<std::uint8_t> SqliteDb::Statement::blob(int c) const {
  const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(m_stmt, c));
  return p ? std::vector<std::uint8_t>(p, p + sqlite3_column_bytes(m_stmt, c)) : std::vector<std::uint8_t>();
}
bool SqliteDb::Statement::isNull(int c) const {
  return sqlite3_column_type(m_stmt, c) == SQLITE_NULL;
}

}  // namespace passo
