// placeholder until scenario_loader.cpp lands
namespace inundate::scenarios {}
