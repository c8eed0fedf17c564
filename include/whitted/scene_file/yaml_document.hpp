#pragma once
// A YAML document as a compact read-only tree. Nodes sit in one array, their scalars in one
// string and their children in one index array, so a file of 100 000 objects costs a few
// allocations, not millions. The plain subset of YAML that generated files use is read by
// yaml_subset.hpp with about a fifth of libyaml's instructions; the rest, and every error, by
// libyaml (Debian's libyaml-dev, the reference C parser; docs/scene-format.md has both readers'
// figures). Both give the same tree.
//
// Anchors and aliases work as YAML gives them: an alias is the anchored node itself. What aliases
// could make a reader do is bounded while the document is parsed, before any of it is read: the
// nodes the aliases add when expanded are counted without expanding them (each anchored node
// knows its expanded size), an alias inside the collection it names (a cycle) is refused, and
// so is nesting deeper than a limit (libyaml's cost grows with the square of the depth). Marks
// are 1-based lines and columns.

#include <yaml.h>

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "yaml_subset.hpp"

namespace whitted::scene_file {

/// A document that is not YAML, with libyaml's description (or a key given twice in one
/// mapping, which YAML forbids) and where it was found.
struct YamlSyntaxError : std::runtime_error {
    YamlSyntaxError(const std::string& message, Mark where) : std::runtime_error(message), mark(where) {}
    Mark mark;
};

/// What a document may ask of its reader (YamlDocument::parse).
struct YamlLimits {
    int depth = 128;                          ///< collections inside collections
    std::uint64_t alias_nodes = 1'000'000;    ///< nodes that aliases add to the document, expanded
};

class YamlDocument {
public:
    /// taken: an item an ItemReader read while the document was parsed (only its mark is kept).
    enum class Kind : std::uint8_t { null, scalar, sequence, map, taken };
    using Index = std::uint32_t;
    static constexpr Index none = ~Index(0);

    struct Node {
        Kind kind = Kind::null;
        Mark mark;
        std::uint32_t first = 0, count = 0;  ///< scalar: text_ range; collections: items_ range (maps: key, value, …)
    };

    /// Reads the items of one sequence, the root mapping's value under `key`, while the document
    /// is parsed: a file of a million objects then never holds their tree. `take` is offered each
    /// item that is a collection with no anchor in it (a later alias could name what it holds),
    /// once, in document order, and before `parse` returns; if it returns true, the document
    /// keeps only a node of kind `taken` with the item's mark in its place. `restart` is called
    /// if the parse starts over (the subset's reader declined the text): what was taken is to
    /// be forgotten.
    ///
    /// Where the subset's reader parses, the items are built in batches of documents of their
    /// own and offered on a second thread while the parse goes on (ItemPipeline: the reading and
    /// the taking each need about half of the time). `take` is then called from one thread at
    /// a time, but not always the parsing one, and what it throws is thrown by `parse` as if it
    /// had been called as the item ended: before any error found later in the text.
    struct ItemReader {
        std::string_view key;
        std::function<bool(const YamlDocument&, Index item, std::size_t position)> take;
        std::function<void()> restart;
    };

    /// Parses the first document of `text`; throws YamlSyntaxError, also for a document beyond
    /// `limits` (the message names the limit), and what `items` throws.
    static YamlDocument parse(std::string_view text, const YamlLimits& limits = {}, const ItemReader* items = nullptr) {
        YamlDocument d;
        if (d.read_subset(text, limits, items)) return d;
        if (items && items->restart) items->restart();
        d = YamlDocument();
        d.read_libyaml(text, limits, items);
        d.reader_ = Reader::libyaml;
        return d;
    }

    /// Which reader parsed a document: the subset's, or libyaml for what lies outside it.
    enum class Reader : std::uint8_t { subset, libyaml };
    Reader reader() const { return reader_; }

    /// The document as libyaml alone reads it (to check the subset's reader against).
    static YamlDocument parse_with_libyaml(std::string_view text, const YamlLimits& limits = {}) {
        YamlDocument d;
        d.read_libyaml(text, limits);
        d.reader_ = Reader::libyaml;
        return d;
    }
    /// The document as the subset's reader reads it, or nothing if it lies outside the subset.
    static std::optional<YamlDocument> parse_subset(std::string_view text, const YamlLimits& limits = {}) {
        YamlDocument d;
        if (!d.read_subset(text, limits)) return std::nullopt;
        return d;
    }

    /// The document's root, or `none` for an empty stream.
    Index root() const { return root_; }
    const Node& node(Index i) const { return nodes_[i]; }
    std::string_view scalar(Index i) const { return std::string_view(text_).substr(nodes_[i].first, nodes_[i].count); }
    /// A collection's i-th item (maps: keys at even, values at odd positions).
    Index item(Index node, std::uint32_t i) const { return items_[nodes_[node].first + i]; }
    /// The value of `key` in a map, or `none`.
    Index find(Index map, std::string_view key) const {
        const Node& m = nodes_[map];
        if (m.kind != Kind::map) return none;
        for (std::uint32_t i = 0; i + 1 < m.count; i += 2) {
            const Index k = items_[m.first + i];
            if (nodes_[k].kind == Kind::scalar && scalar(k) == key) return items_[m.first + i + 1];
        }
        return none;
    }

private:
    /// Turns a reader's events into the tree, bounding what aliases and nesting may cost.
    class ItemPipeline;

    class Builder {
    public:
        Builder(YamlDocument& d, const YamlLimits& limits, const ItemReader* items, ItemPipeline* pipeline = nullptr,
                int depth_offset = 0)
            : d_(d), limits_(limits), items_(items), pipeline_(pipeline), depth_offset_(depth_offset) {}

        void document_start(Mark mark) {
            if (++documents_ > 1) throw YamlSyntaxError("YAML syntax error: a scene file holds one YAML document, this is a second", mark);
        }
        void scalar(std::string_view value, bool plain, Mark mark, const char* anchor = nullptr) {
            if (item_) return item_->scalar(value, plain, mark, anchor);
            const bool null_spelling = value.empty() || (value.size() <= 4 && (value == "~" || value == "null" || value == "Null" || value == "NULL"));
            if (plain && null_spelling) {
                add({Kind::null, mark, 0, 0}, anchor);
            } else {
                add({Kind::scalar, mark, std::uint32_t(d_.text_.size()), std::uint32_t(value.size())}, anchor);
                d_.text_ += value;
            }
        }
        void alias(const char* name, Mark mark) {
            if (item_) return item_->alias(name, mark);  // not from the subset's reader, which alone pipelines
            const auto it = anchors_.find(name);
            if (it == anchors_.end()) throw YamlSyntaxError("YAML syntax error: an alias names no anchor defined before it", mark);
            if (it->second.expanded == 0)
                throw YamlSyntaxError("the alias *" + it->first.substr(0, 64) + " is inside the collection it names (a cycle)", mark);
            expanded_ += it->second.expanded;
            if (expanded_ - (d_.nodes_.size() + forgotten_) > limits_.alias_nodes)
                throw YamlSyntaxError("aliases expand the document by more than " + std::to_string(limits_.alias_nodes) +
                                          " nodes (the scene-file limit 'alias_nodes')", mark);
            if (open_.empty()) d_.root_ = it->second.node;
            else children_.push_back(it->second.node);
        }
        void open(bool map, Mark mark, const char* anchor = nullptr) {
            if (item_) {
                ++item_depth_;
                return item_->open(map, mark, anchor);
            }
            if (int(open_.size()) + depth_offset_ >= limits_.depth)
                throw YamlSyntaxError("nests collections more than " + std::to_string(limits_.depth) + " deep (the scene-file limit 'depth')", mark);
            if (pipeline_ && !anchor && !open_.empty() && open_.back().streamed) {
                // An item of the streamed sequence: a placeholder here, its tree in the pipeline's batch.
                const std::size_t position = children_.size() - open_.back().children_start;
                const Index placeholder = add({Kind::taken, mark, 0, 0}, nullptr);
                item_ = &pipeline_->begin_item(placeholder, position, int(open_.size()));
                item_depth_ = 1;
                return item_->open(map, mark, anchor);
            }
            const std::uint64_t before = expanded_;
            const bool streamed = !map && streams_under_key();
            const std::size_t anchors_before = anchors_defined_;
            if (anchor) open_anchors_.emplace_back(anchor);
            open_.push_back({add({map ? Kind::map : Kind::sequence, mark, 0, 0}, anchor), children_.size(), before,
                             anchor != nullptr, streamed, anchors_before, d_.items_.size(), d_.text_.size()});
        }
        void close(bool map) {
            if (item_) {
                item_->close(map);
                if (--item_depth_ == 0) {
                    item_ = nullptr;
                    pipeline_->end_item();
                }
                return;
            }
            const Open o = open_.back();
            open_.pop_back();
            if (o.anchored) {  // unless a later node took the name over
                Anchor& a = anchors_[open_anchors_.back()];
                if (a.node == o.node) a.expanded = expanded_ - o.expanded_before;
                open_anchors_.pop_back();
            }
            if (map) d_.refuse_repeated_keys(children_, o.children_start);
            // Children were added after the collection: its node is still where it was.
            d_.nodes_[o.node].first = std::uint32_t(d_.items_.size());
            d_.nodes_[o.node].count = std::uint32_t(children_.size() - o.children_start);
            d_.items_.insert(d_.items_.end(), children_.begin() + std::ptrdiff_t(o.children_start), children_.end());
            children_.resize(o.children_start);
            if (!pipeline_ && !open_.empty() && open_.back().streamed && anchors_defined_ == o.anchors_before) {
                const std::size_t position = children_.size() - open_.back().children_start - 1;
                if (items_->take(d_, o.node, position)) {  // keep only a placeholder
                    forgotten_ += d_.nodes_.size() - (o.node + 1);
                    d_.nodes_.resize(o.node + 1);
                    d_.items_.resize(o.items_before);
                    d_.text_.resize(o.text_before);
                    d_.nodes_[o.node] = {Kind::taken, d_.nodes_[o.node].mark, 0, 0};
                }
            }
        }

    private:
        struct Open {
            Index node;
            std::size_t children_start;     ///< where this collection's children begin on the stack
            std::uint64_t expanded_before;  ///< the document's expanded node count when it began
            bool anchored;                  ///< it has an anchor (on open_anchors_)
            bool streamed;                  ///< the sequence whose items go to the ItemReader
            std::size_t anchors_before;     ///< anchors defined before it began
            std::size_t items_before, text_before;  ///< the document's sizes when it began
        };
        struct Anchor {
            Index node;
            std::uint64_t expanded;  ///< the nodes it stands for, aliases in it expanded; 0: still open
        };

        Index add(Node n, const char* anchor) {
            const Index i = Index(d_.nodes_.size());
            d_.nodes_.push_back(n);
            ++expanded_;
            const bool collection = n.kind == Kind::sequence || n.kind == Kind::map;
            // A scalar's expanded size is 1; a collection's is known when it ends.
            if (anchor) {
                anchors_[anchor] = {i, collection ? 0u : 1u};
                ++anchors_defined_;
            }
            if (open_.empty()) d_.root_ = i;
            else children_.push_back(i);
            return i;
        }

        /// Whether a sequence opened now is the one the ItemReader reads: the root mapping's
        /// value under its key.
        bool streams_under_key() const {
            if (!items_ || open_.size() != 1 || d_.nodes_[open_[0].node].kind != Kind::map) return false;
            const std::size_t in_root = children_.size() - open_[0].children_start;
            if (in_root % 2 == 0) return false;  // a key, not a value
            const Node& key = d_.nodes_[children_.back()];
            return key.kind == Kind::scalar && std::string_view(d_.text_).substr(key.first, key.count) == items_->key;
        }

        YamlDocument& d_;
        const YamlLimits& limits_;
        const ItemReader* items_;
        ItemPipeline* pipeline_;
        int depth_offset_;          ///< collections around this document's root (a pipelined item's)
        Builder* item_ = nullptr;   ///< the builder of the pipelined item being read, if any
        int item_depth_ = 0;        ///< its collections open
        std::size_t anchors_defined_ = 0;
        std::uint64_t forgotten_ = 0;  ///< nodes of taken items, gone from nodes_
        std::vector<Open> open_;
        std::vector<std::string> open_anchors_;  ///< the anchors of the anchored collections in open_
        std::vector<Index> children_;
        std::map<std::string, Anchor, std::less<>> anchors_;
        std::uint64_t expanded_ = 0;  ///< the document's nodes with its aliases expanded (nodes_ holds them unexpanded)
        int documents_ = 0;
    };

    /// The items of the streamed sequence, built by the parsing thread in batches (a document
    /// holding a few thousand items' trees, each its own root) and offered to the ItemReader by
    /// a worker thread, started once there is more than one batch. Each batch is reused once
    /// offered; an item declined is copied out first, and grafted into the document in its
    /// placeholder's place once the parse is done. Errors keep document order: the worker's come
    /// from items before everything the parser has read since, so they win over the parser's.
    class ItemPipeline {
    public:
        ItemPipeline(YamlDocument& d, const YamlLimits& limits, const ItemReader& items) : d_(d), limits_(limits), items_(items) {}
        ItemPipeline(const ItemPipeline&) = delete;
        ItemPipeline& operator=(const ItemPipeline&) = delete;
        ~ItemPipeline() { stop(); }

        /// The builder of a new item's tree, `depth` collections deep in the document.
        Builder& begin_item(Index placeholder, std::size_t position, int depth) {
            if (!filling_) filling_ = fresh_batch();
            if (!filling_->builder || filling_->depth != depth) {
                filling_->builder.emplace(*filling_->doc, limits_, nullptr, nullptr, depth);
                filling_->depth = depth;
            }
            filling_->items.push_back({Index(0), placeholder, position});
            item_open_ = true;
            return *filling_->builder;
        }
        void end_item() {
            item_open_ = false;
            filling_->items.back().root = filling_->doc->root_;
            if (filling_->items.size() == batch_items) submit();
        }

        /// After a parse that read the whole text: every item offered, the declined ones grafted.
        void finish() {
            drain();
            for (const Declined& k : declined_) d_.graft(k.placeholder, *declined_doc_, k.root);
        }
        /// After a parse that threw: the items read before the error are offered first, and an
        /// error of theirs is thrown in its place.
        [[noreturn]] void fail(std::exception_ptr parse_error) {
            drain();  // throws an item's error: it lies earlier in the text
            std::rethrow_exception(parse_error);
        }
        /// Stops the worker; what was offered is forgotten by the caller (ItemReader::restart).
        void stop() {
            {
                std::lock_guard lock(mutex_);
                stopping_ = true;
            }
            wake_.notify_all();
            if (worker_.joinable()) worker_.join();
        }

    private:
        struct Item {
            Index root, placeholder;
            std::size_t position;
        };
        struct Batch {
            std::unique_ptr<YamlDocument> doc = std::make_unique<YamlDocument>();  // a pointer: YamlDocument is not complete here
            std::optional<Builder> builder;
            int depth = 0;
            std::vector<Item> items;
        };
        struct Declined {
            Index placeholder, root;  ///< root: in declined_doc_
        };
        static constexpr std::size_t batch_items = 2048, batches_in_flight = 4;

        std::unique_ptr<Batch> fresh_batch() {
            std::unique_lock lock(mutex_);
            if (spare_.empty()) return std::make_unique<Batch>();
            std::unique_ptr<Batch> b = std::move(spare_.back());
            spare_.pop_back();
            return b;
        }

        /// Hands the filled batch over: to the worker (started with the first one), inline
        /// when there is none (a document with one batch of items).
        void submit() {
            std::unique_lock lock(mutex_);
            if (!worker_.joinable()) worker_ = std::thread([this] { run(); });
            room_.wait(lock, [&] { return queue_.size() < batches_in_flight || error_; });
            if (error_) {  // an earlier item's error: the parse goes no further
                const std::exception_ptr e = error_;
                lock.unlock();
                std::rethrow_exception(e);  // through fail(), which joins the worker
            }
            queue_.push_back(std::move(filling_));
            lock.unlock();
            wake_.notify_one();
        }

        /// Offers every item read so far (not one the parse threw inside), and throws the first
        /// item error.
        void drain() {
            if (item_open_) {
                filling_->items.pop_back();
                item_open_ = false;
            }
            const bool pending = filling_ && !filling_->items.empty();
            if (worker_.joinable()) {
                {
                    std::unique_lock lock(mutex_);
                    if (pending) {
                        room_.wait(lock, [&] { return queue_.size() < batches_in_flight || error_; });
                        if (!error_) queue_.push_back(std::move(filling_));
                    }
                    draining_ = true;
                }
                wake_.notify_all();
                worker_.join();
            } else if (pending && !error_) {
                offer(*filling_);
                recycle(std::move(filling_));
            }
            if (error_) std::rethrow_exception(error_);
        }

        void run() {
            for (;;) {
                std::unique_ptr<Batch> b;
                {
                    std::unique_lock lock(mutex_);
                    wake_.wait(lock, [&] { return stopping_ || draining_ || !queue_.empty(); });
                    if (stopping_ || queue_.empty()) return;
                    b = std::move(queue_.front());
                    queue_.pop_front();
                }
                room_.notify_one();
                try {
                    offer(*b);
                } catch (...) {
                    std::lock_guard lock(mutex_);
                    error_ = std::current_exception();
                    room_.notify_all();
                    return;
                }
                recycle(std::move(b));
            }
        }

        /// Offers a batch's items in order; the declined are copied out, to be grafted.
        void offer(const Batch& b) {
            for (const Item& item : b.items) {
                if (items_.take(*b.doc, item.root, item.position)) continue;
                const auto root = Index(declined_doc_->nodes_.size());
                declined_doc_->nodes_.emplace_back();
                declined_doc_->graft(root, *b.doc, item.root);
                declined_.push_back({item.placeholder, root});
            }
        }
        /// An offered batch, cleared for reuse.
        void recycle(std::unique_ptr<Batch> b) {
            std::lock_guard lock(mutex_);
            b->doc->nodes_.clear();
            b->doc->items_.clear();
            b->doc->text_.clear();
            b->items.clear();
            b->builder.reset();
            spare_.push_back(std::move(b));
        }

        YamlDocument& d_;
        const YamlLimits& limits_;
        const ItemReader& items_;
        std::unique_ptr<Batch> filling_;  ///< the parser's
        // The worker's until it is joined:
        std::vector<Declined> declined_;
        std::unique_ptr<YamlDocument> declined_doc_ = std::make_unique<YamlDocument>();
        std::mutex mutex_;
        std::condition_variable wake_, room_;
        std::deque<std::unique_ptr<Batch>> queue_;
        std::vector<std::unique_ptr<Batch>> spare_;
        std::exception_ptr error_;
        bool stopping_ = false, draining_ = false;
        bool item_open_ = false;  ///< the last item of `filling_` is still being read
        std::thread worker_;
    };

    bool read_subset(std::string_view text, const YamlLimits& limits, const ItemReader* items = nullptr) {
        if (!items) {
            Builder builder(*this, limits, nullptr);
            return yaml_subset::read(text, builder);
        }
        ItemPipeline pipeline(*this, limits, *items);
        Builder builder(*this, limits, items, &pipeline);
        bool read = false;
        try {
            read = yaml_subset::read(text, builder);
        } catch (...) {
            pipeline.fail(std::current_exception());
        }
        // Declined by the subset: the pipeline's destructor stops its worker before the caller
        // restarts the reader and reads the text again through libyaml.
        if (!read) return false;
        pipeline.finish();
        return true;
    }

    /// Copies `node` of `from` (a pipelined item's tree) into node `at` of this document.
    void graft(Index at, const YamlDocument& from, Index node) {
        const Node& n = from.nodes_[node];
        if (n.kind == Kind::scalar) {
            nodes_[at] = {Kind::scalar, n.mark, std::uint32_t(text_.size()), n.count};
            text_ += from.scalar(node);
            return;
        }
        if (n.kind != Kind::map && n.kind != Kind::sequence) {
            nodes_[at] = n;
            return;
        }
        const auto first_child = Index(nodes_.size());
        nodes_.resize(nodes_.size() + n.count);
        nodes_[at] = {n.kind, n.mark, std::uint32_t(items_.size()), n.count};
        for (std::uint32_t i = 0; i < n.count; ++i) items_.push_back(first_child + i);
        for (std::uint32_t i = 0; i < n.count; ++i) graft(first_child + i, from, from.item(node, i));
    }

    void read_libyaml(std::string_view text, const YamlLimits& limits, const ItemReader* items = nullptr) {
        yaml_parser_t parser;
        if (!yaml_parser_initialize(&parser)) throw std::runtime_error("libyaml: out of memory");
        yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()), text.size());
        struct Guard {
            yaml_parser_t* p;
            ~Guard() { yaml_parser_delete(p); }
        } guard{&parser};
        Builder builder(*this, limits, items);
        const auto name = [](const yaml_char_t* anchor) { return reinterpret_cast<const char*>(anchor); };
        for (bool done = false; !done;) {
            yaml_event_t event;
            if (!yaml_parser_parse(&parser, &event)) {
                std::string message = std::string("YAML syntax error: ") + (parser.problem ? parser.problem : "unreadable YAML");
                if (parser.context) message += std::string(" ") + parser.context;
                throw YamlSyntaxError(message, {int(parser.problem_mark.line) + 1, int(parser.problem_mark.column) + 1});
            }
            struct EventGuard {
                yaml_event_t* e;
                ~EventGuard() { yaml_event_delete(e); }
            } event_guard{&event};
            const Mark mark{int(event.start_mark.line) + 1, int(event.start_mark.column) + 1};
            switch (event.type) {
            case YAML_DOCUMENT_START_EVENT: builder.document_start(mark); break;
            case YAML_SCALAR_EVENT:
                builder.scalar(std::string_view(reinterpret_cast<const char*>(event.data.scalar.value), event.data.scalar.length),
                               event.data.scalar.style == YAML_PLAIN_SCALAR_STYLE, mark, name(event.data.scalar.anchor));
                break;
            case YAML_ALIAS_EVENT: builder.alias(name(event.data.alias.anchor), mark); break;
            case YAML_SEQUENCE_START_EVENT: builder.open(false, mark, name(event.data.sequence_start.anchor)); break;
            case YAML_MAPPING_START_EVENT: builder.open(true, mark, name(event.data.mapping_start.anchor)); break;
            case YAML_SEQUENCE_END_EVENT: builder.close(false); break;
            case YAML_MAPPING_END_EVENT: builder.close(true); break;
            case YAML_STREAM_END_EVENT: done = true; break;
            default: break;
            }
        }
    }

    /// A key given twice in one mapping (pairs from `start` in `children`) is an error at the
    /// second, naming the first: YAML forbids it, and a reader would silently take one of them.
    void refuse_repeated_keys(const std::vector<Index>& children, std::size_t start) const {
        const std::size_t pairs = (children.size() - start) / 2;
        if (pairs < 2) return;
        if (pairs <= 8) {  // the common case, without allocating: every pair of keys
            for (std::size_t j = start + 2; j + 1 < children.size(); j += 2)
                for (std::size_t i = start; i < j; i += 2)
                    if (nodes_[children[i]].kind == Kind::scalar && nodes_[children[j]].kind == Kind::scalar &&
                        scalar(children[i]) == scalar(children[j]))
                        repeated(children[i], children[j]);
            return;
        }
        std::vector<Index> keys;
        keys.reserve(pairs);
        for (std::size_t i = start; i + 1 < children.size(); i += 2)
            if (nodes_[children[i]].kind == Kind::scalar) keys.push_back(children[i]);
        // Stable by key, so that of equal keys the first written comes first.
        std::stable_sort(keys.begin(), keys.end(), [&](Index a, Index b) { return scalar(a) < scalar(b); });
        for (std::size_t i = 1; i < keys.size(); ++i) {
            if (scalar(keys[i]) == scalar(keys[i - 1])) repeated(keys[i - 1], keys[i]);
        }
    }
    [[noreturn]] void repeated(Index first, Index second) const {
        const Mark at = nodes_[first].mark;
        throw YamlSyntaxError("the key '" + std::string(scalar(second)) + "' is given twice in one mapping (first at line " +
                                  std::to_string(at.line) + ", column " + std::to_string(at.column) + ")",
                              nodes_[second].mark);
    }

    std::vector<Node> nodes_;
    std::vector<Index> items_;
    std::string text_;
    Index root_ = none;
    Reader reader_ = Reader::subset;
};

}  // namespace whitted::scene_file
