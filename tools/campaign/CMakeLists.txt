# vgr-campaign: the randomized scene campaign. Draws valid scenes from a seed (rectangles,
# squares and discs, twins, tilts, motions, occluders, printed tables, cameras; contours on a car
# or a tilted plate), runs each with vgr-operator --headless in lockstep, two at a time, judges
# the reports against the issue's thresholds and writes every failing scene out to reproduce it.
add_library(vgr_campaign STATIC
  CampaignRandom.h
  SceneGenerator.h SceneGenerator.cpp
  SceneParts.h TrackingScene.cpp ContourScene.cpp
  CampaignJudge.h CampaignJudge.cpp
  ProcessPool.h ProcessPool.cpp
  ExpectedFailures.h ExpectedFailures.cpp
  CampaignTable.h CampaignTable.cpp)
target_include_directories(vgr_campaign PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vgr_campaign PUBLIC vgr::drivers nlohmann_json::nlohmann_json)
vgr_set_warnings(vgr_campaign)

add_executable(vgr-campaign main.cpp CampaignOptions.h CampaignOptions.cpp)
target_link_libraries(vgr-campaign PRIVATE vgr_campaign)
vgr_set_warnings(vgr-campaign)
# The headless runs it starts: vgr-operator beside it (built and installed with it).
add_dependencies(vgr-campaign vgr-operator)
install(TARGETS vgr-campaign RUNTIME DESTINATION bin)
