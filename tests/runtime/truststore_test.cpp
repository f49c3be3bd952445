// The trust store of PythonFunc code (truststore.h): a file trusted by path and content, a
// changed one untrusted again, the store written where XDG_CONFIG_HOME says.
#include <cstdlib>
#include <fstream>

#include "runtimetest.h"
#include "somod/runtime/truststore.h"

namespace somod::runtime {
namespace {

class Trust : public somod::test::TestFolder {
protected:
    void write(const std::string& name, const std::string& text) const { std::ofstream(folder / name) << text; }
};

TEST_F(Trust, AFileIsTrustedUntilItChanges)
{
    write("a.so", "one");
    write("b.so", "two");
    TrustStore store(folder / "config" / "somod" / "trusted");
    EXPECT_FALSE(store.trusts(folder / "a.so"));
    std::string error;
    ASSERT_TRUE(store.trust(folder / "a.so", error)) << error;
    EXPECT_TRUE(store.trusts(folder / "a.so"));
    EXPECT_TRUE(store.trusts(folder / "config" / ".." / "a.so"));  // the same file by another path
    EXPECT_FALSE(store.trusts(folder / "b.so"));
    // Another store on the same file remembers it.
    EXPECT_TRUE(TrustStore(store.file()).trusts(folder / "a.so"));
    write("a.so", "one, changed");
    EXPECT_FALSE(store.trusts(folder / "a.so"));
    ASSERT_TRUE(store.trust(folder / "a.so", error)) << error;
    EXPECT_TRUE(store.trusts(folder / "a.so"));
    ASSERT_TRUE(store.forget(folder / "a.so", error)) << error;
    EXPECT_FALSE(store.trusts(folder / "a.so"));
    std::filesystem::remove(folder / "b.so");
    EXPECT_FALSE(store.trust(folder / "b.so", error));
    EXPECT_FALSE(error.empty());
}

TEST_F(Trust, TheStoreIsOneLineAFileInTheConfigFolder)
{
    write("a.so", "abc");
    const char* old = std::getenv("XDG_CONFIG_HOME");
    const std::string saved = old ? old : "";
    setenv("XDG_CONFIG_HOME", (folder / "config").c_str(), 1);
    EXPECT_EQ(TrustStore::defaultFile(), folder / "config" / "somod" / "trusted");
    TrustStore store;
    std::string error;
    ASSERT_TRUE(store.trust(folder / "a.so", error)) << error;
    old ? setenv("XDG_CONFIG_HOME", saved.c_str(), 1) : unsetenv("XDG_CONFIG_HOME");
    const auto text = somod::test::readText(folder / "config" / "somod" / "trusted");
    EXPECT_NE(text.find("\nba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad " +
                        std::filesystem::weakly_canonical(folder / "a.so").string() + "\n"),
              std::string::npos)
        << text;
}

TEST(TrustStoreAsks, AboutObjectsWithPythonFunc)
{
    EXPECT_TRUE(hasPythonFunc(*test::compileText("SMART OBJECT DESCRIPTION\nBEHAVIORS :\nBEHAVIOR b\n"
                                                 "  PythonFunc f()\nEND\nEND\n")));
    EXPECT_FALSE(hasPythonFunc(*test::compileTemplate("desk")));
}

}  // namespace
}  // namespace somod::runtime
