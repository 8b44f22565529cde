// vgr::ui sources are added by the GUI work.
