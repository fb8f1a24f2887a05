#pragma once
// Export an animation in one dialog: the view, the number of frames, the frame size, PNG frames
// into a folder or one Ogg video, where, then the progress with Cancel in the same dialog.
#include <QDialog>
#include <QSize>
#include <functional>
#include <optional>

#include "quatviz/presentation.hpp"

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QSpinBox;

namespace quatviz::gui {

class AnimationDialog : public QDialog {
  Q_OBJECT
 public:
  /// What the student chose.
  struct Choice {
    ViewKind view = ViewKind::S3;
    int frames = 48;
    QSize size{960, 720};
    /// A folder for PNG frames, or a file ending in .ogv.
    QString path;
  };
  /// Writes the animation of the choice, telling `progress` after each frame (false cancels);
  /// true when written, false when cancelled or refused (said by the window).
  using Export = std::function<bool(const Choice&, const std::function<bool(int done, int total)>& progress)>;

  /// Starts from the last choice (kept in the settings) with `view` selected; `folder` is where
  /// the destination starts.
  AnimationDialog(ViewKind view, const QString& folder, Export exportAnimation, QWidget* parent = nullptr);

  /// The choice as the dialog shows it now; empty with the reason when a field is not valid.
  std::optional<Choice> choice(QString* problem = nullptr) const;
  /// The dialog's controls, for the keyboard and for tests.
  QComboBox* viewBox() const { return view_; }
  QSpinBox* framesBox() const { return frames_; }
  QLineEdit* sizeEdit() const { return size_; }
  QComboBox* formatBox() const { return format_; }
  QLineEdit* destinationEdit() const { return destination_; }
  QProgressBar* progressBar() const { return progress_; }
  QDialogButtonBox* buttons() const { return buttons_; }
  /// Starts the export (the Export button); while it runs, Cancel stops it.
  void start();
  bool isExporting() const { return exporting_; }

 private:
  void browse();
  /// The destination follows the format: a folder, or a file ending in .ogv.
  void formatChanged();

  Export export_;
  QComboBox* view_ = nullptr;
  QSpinBox* frames_ = nullptr;
  QLineEdit* size_ = nullptr;
  QComboBox* format_ = nullptr;
  QLineEdit* destination_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
  bool exporting_ = false;
  bool cancelled_ = false;
};

}  // namespace quatviz::gui
