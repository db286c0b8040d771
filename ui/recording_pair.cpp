#include "recording_pair.h"

#include <QDir>
#include <QFileInfo>

#include "estimation/recording.h"

namespace passo {

namespace {
// The sensor that goes with `placement` in Review: the other foot, or a shank's thigh.
QString partnerOf(const QString& placement) {
  if (placement.startsWith(QStringLiteral("foot_")))
    return QString::fromStdString(oppositeFoot(placement.toStdString()));
  if (placement.startsWith(QStringLiteral("shank_"))) return QStringLiteral("thigh_") + placement.mid(6);
  return {};
}
}  // namespace

std::optional<PairedRecording> pairedRecording(const QString& path) {
  const QFileInfo file(path);
  const QString base = file.completeBaseName();
  for (const QString& placement : {QStringLiteral("foot_left"), QStringLiteral("foot_right"),
                                   QStringLiteral("shank_left"), QStringLiteral("shank_right")}) {
    const QString suffix = QStringLiteral("-") + placement;
    if (!base.endsWith(suffix)) continue;
    const QString partner = partnerOf(placement);
    const QString other = file.dir().filePath(base.left(base.size() - suffix.size()) + QStringLiteral("-") + partner +
                                              QStringLiteral(".csv"));
    if (!QFileInfo::exists(other)) return std::nullopt;
    return PairedRecording{other, partner};
  }
  return std::nullopt;
}

}  // namespace passo
