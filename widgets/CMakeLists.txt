# scantag_widgets: Qt6 widgets and our own VTK bridge. Never VTK::GUISupportQt (Qt5 in Debian).
