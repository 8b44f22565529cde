# Sources of core/recording, added to vgr::core.
