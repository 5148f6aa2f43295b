// The collective vote that ends each stage of a distributed run: every rank says how its part
// of the stage went, and every rank hears the same verdict before anyone starts the next
// collective. Without it a rank that failed (a bad piece found late, an out-of-memory) would
// leave the others waiting in the next exchange for ever.
#ifndef ElasticQuad_RankAgreement_h
#define ElasticQuad_RankAgreement_h

#include <string>

class vtkMultiProcessController;

namespace ElasticQuadPiece
{
/// Every rank calls this with the outcome of the same stage ("" when its part went well) and
/// gets the same answer: "" when every rank's part went well, else the error of the lowest
/// rank that failed, as "rank R: <its error>". Two collectives (a reduction, a broadcast).
std::string AgreeOnError(vtkMultiProcessController* controller, const std::string& localError);

/// For the tests of the vote: throws std::runtime_error("injected failure on rank R while
/// <stage>") when ELASTICQUAD_TEST_FAIL names this rank and stage ("R:<stage>", e.g.
/// "1:receiving the sweep job"); does nothing otherwise.
void InjectTestFailure(int rank, const char* stage);
} // namespace ElasticQuadPiece

#endif
