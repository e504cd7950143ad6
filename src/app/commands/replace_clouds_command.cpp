#include "app/commands/replace_clouds_command.h"

namespace seamline::app {

ReplaceCloudsCommand::ReplaceCloudsCommand(Session* session, std::vector<CloudSource> sources,
                                           std::shared_ptr<const PointCloud> cloud, const QString& text)
    : QUndoCommand(text), session_(session), before_(session->cloudState()) {
  after_.sources = std::move(sources);
  after_.cloud = std::move(cloud);
  after_.detection.config = before_.detection.config;  // the parameters stay; the results belong to the old cloud
}

}  // namespace seamline::app
